#!/usr/bin/env python3
"""Markdown tables from weights/eval.json and weights/eval_ratio_sweep.json (the README's
and weights/README.md's results tables are this script's output, never typed in).

Usage: scripts/eval_tables.py [weights/eval.json] [weights/eval_ratio_sweep.json]
                               [weights/eval_where2comm_sweep.json]
       scripts/eval_tables.py --selection weights/val_selection.json
         (model selection on the validation seed: keys before_<method> / after_<method>)
       scripts/eval_tables.py --robustness weights/robustness.json
         (AP@0.7 under partner pose noise and latency: scripts/robustness_sweep.sh's rows)
"""
import json
import sys

METHODS = ["none", "late", "early", "fcooper", "core", "core_norecon", "attfuse", "v2vnet",
           "disconet", "where2comm"]


def ci(row, key):
    v = row.get(key)
    lo, hi = row.get(key + "_ci", [None, None])
    if v is None:
        return "-"
    return f"{v:.3f} [{lo:.3f}, {hi:.3f}]" if lo is not None else f"{v:.3f}"


def bucket(row, name, key):
    b = row.get("by_partners", {}).get(name)
    return ci(b, key) if b else "-"


def main_table(ev, suffix, title):
    print(f"\n{title}\n")
    print("| method | AP@0.5 | AP@0.7 | AP@0.7 with a partner | AP@0.7 alone "
          "| IoU vehicle | IoU road | IoU lane | KB/msg | frames / time steps |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for m in METHODS:
        r = ev.get(m + suffix)
        if not r:
            continue
        kb = r.get("kb_per_message")
        print(f"| {m} | {ci(r, 'ap50')} | {ci(r, 'ap70')} | {bucket(r, '1+', 'ap70')} "
              f"| {bucket(r, '0', 'ap70')} | {r['iou_vehicle']:.3f} | {r['iou_road']:.3f} "
              f"| {r['iou_lane']:.3f} | {kb if kb is None else f'{kb:.1f}'} "
              f"| {r['frames']} / {r.get('time_steps', '-')} |")


def sweep_table(sw, main=None):
    rows = []
    for k, v in sw.items():
        for prefix, quant in (("core_ratio_", "int8"), ("core_fp16_ratio_", "fp16")):
            if k.startswith(prefix):
                rows.append((float(k[len(prefix):]), quant, v))
    if main and main.get("core"):  # the default row, unless the sweep holds it already
        default = main["core"]["settings"]["ratio"]
        rows = [r for r in rows if not (abs(r[0] - default) < 1e-6 and r[1] == "int8")]
        rows.append((default, "int8 (default)", main["core"]))
    if not rows:
        return
    rows.sort(key=lambda r: (-r[2].get("kb_per_message", 0)))
    print("\n`core` AP against bytes on the held-out seeds of the trained scenarios: spatial ratio and wire values (same weights, same 1000 frames)\n")
    print("| ratio | values | KB/msg | AP@0.5 | AP@0.7 | AP@0.7 with a partner |")
    print("|---|---|---|---|---|---|")
    for ratio, quant, r in rows:
        print(f"| {ratio:g} | {quant} | {r.get('kb_per_message', 0):.1f} | {ci(r, 'ap50')} | "
              f"{ci(r, 'ap70')} | {bucket(r, '1+', 'ap70')} |")


def threshold_table(sw, main=None):
    rows = [(float(k[len("where2comm_threshold_"):]), v) for k, v in sw.items()
            if k.startswith("where2comm_threshold_")]
    if not rows:
        return
    default = main.get("where2comm", {}).get("settings", {}).get("confidence_threshold") \
        if main else None
    rows.sort(key=lambda r: -r[1].get("kb_per_message", 0))
    print("\n`where2comm` AP against bytes on the held-out seeds of the trained scenarios: "
          "confidence threshold of the cells sent (same weights, same frames)\n")
    print("| threshold | KB/msg | AP@0.5 | AP@0.7 | AP@0.7 with a partner |")
    print("|---|---|---|---|---|")
    for t, r in rows:
        mark = " (default)" if default is not None and abs(t - default) < 1e-12 else ""
        print(f"| {t:g}{mark} | {r.get('kb_per_message', 0):.1f} | {ci(r, 'ap50')} | "
              f"{ci(r, 'ap70')} | {bucket(r, '1+', 'ap70')} |")


def selection_table(val):
    print("\n| method | AP@0.5 before | AP@0.7 before | AP@0.5 after | AP@0.7 after "
          "| AP@0.7 after, with a partner | IoU road after | frames |")
    print("|---|---|---|---|---|---|---|---|")
    for m in METHODS + sorted(k[len("after_"):] for k in val
                              if k.startswith("after_") and k[len("after_"):] not in METHODS):
        b, a = val.get("before_" + m), val.get("after_" + m)
        if not a:
            continue
        print(f"| {m} | {ci(b, 'ap50') if b else '-'} | {ci(b, 'ap70') if b else '-'} "
              f"| {ci(a, 'ap50')} | {ci(a, 'ap70')} | {bucket(a, '1+', 'ap70')} "
              f"| {a['iou_road']:.3f} | {a['frames']} |")


def robustness_tables(rows):
    noise = sorted({k.split("_noise")[1] for k in rows if "_noise" in k}, key=float)
    latency = sorted({k.split("_latency")[1] for k in rows if "_latency" in k}, key=int)
    for title, keys, label in (
            ("Gaussian noise on the partners' x, y (sigma, m) and heading (sigma, deg)", [
                f"_noise{n}" for n in noise], [f"{n} m / {n} deg" for n in noise]),
            ("Latency of the partners' data (steps of 100 ms)", [f"_latency{k}" for k in latency],
             [f"{int(k) * 100} ms" for k in latency])):
        print(f"\n{title}, AP@0.7 [95% interval]\n")
        print("| method | " + " | ".join(label) + " |")
        print("|---" * (1 + len(label)) + "|")
        for m in METHODS:
            if any(m + k in rows for k in keys):
                print(f"| {m} | " + " | ".join(ci(rows[m + k], "ap70") if m + k in rows else "-"
                                               for k in keys) + " |")


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--robustness":
        robustness_tables(json.load(open(sys.argv[2])))
        sys.exit(0)
    if len(sys.argv) > 2 and sys.argv[1] == "--selection":
        selection_table(json.load(open(sys.argv[2])))
        sys.exit(0)
    ev = json.load(open(sys.argv[1] if len(sys.argv) > 1 else "weights/eval.json"))
    main_table(ev, "", "Held-out SUMO seeds 101-103 of the four trained scenarios")
    main_table(ev, "@osm_town", "osm_town (never trained on), seeds 101-103")
    try:
        sweep_table(json.load(open(sys.argv[2] if len(sys.argv) > 2 else
                                   "weights/eval_ratio_sweep.json")), ev)
    except FileNotFoundError:
        pass
    try:
        threshold_table(json.load(open(sys.argv[3] if len(sys.argv) > 3 else
                                       "weights/eval_where2comm_sweep.json")), ev)
    except FileNotFoundError:
        pass
