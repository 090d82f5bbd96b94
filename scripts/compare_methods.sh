#!/usr/bin/env bash
# One `coopsim run` per method on the default scenario at 0% and 30% loss, then the
# summary numbers side by side: runs/compare/table.md and runs/compare/table.json.
#
#   scripts/compare_methods.sh [--steps S] [--methods "core none"] [--losses "0 0.3"]
#                              [--out runs/compare] [--coopsim build/release/bin/coopsim]
#                              [-- extra coopsim run options...]
#
# Each run writes runs/compare/<method>_loss<P>/ (summary.json, jsonl logs, PNGs) as it
# goes; a run that fails is marked in the table and the others still run. Each method
# uses its shipped weights (coopsim run's default). Rerunning overwrites the folders.
set -euo pipefail

cd "$(dirname "$0")/.."
steps=600
methods="none early late fcooper core core_norecon attfuse v2vnet disconet where2comm"
losses="0 0.3"
out=runs/compare
coopsim=build/release/bin/coopsim
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --steps) steps="$2"; shift 2 ;;
    --methods) methods="$2"; shift 2 ;;
    --losses) losses="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --coopsim) coopsim="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "compare_methods.sh: unknown option '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
[[ -x "$coopsim" ]] || { echo "compare_methods.sh: $coopsim is not built" >&2; exit 1; }
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
mkdir -p "$out"

n_runs=0
for m in $methods; do for p in $losses; do n_runs=$((n_runs + 1)); done; done
i=0
for m in $methods; do
  for p in $losses; do
    i=$((i + 1))
    dir="$out/${m}_loss${p}"
    echo "[$i/$n_runs] coopsim run --method $m --loss $p --steps $steps --out $dir"
    if ! "$coopsim" run scenarios/urban_grid/scenario.yaml --method "$m" --loss "$p" \
        --steps "$steps" --out "$dir" "${extra[@]}"; then
      echo "compare_methods.sh: run $m at loss $p failed (see $dir)" >&2
    fi
  done
done

# Collate what exists now (a failed run shows its error instead of numbers).
python3 - "$out" "$methods" "$losses" <<'PY'
import json, os, sys
out, methods, losses = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
rows = []
for m in methods:
    for p in losses:
        path = os.path.join(out, f"{m}_loss{p}", "summary.json")
        row = {"method": m, "loss": float(p), "dir": os.path.dirname(path)}
        try:
            with open(path) as f:
                s = json.load(f)
        except (OSError, ValueError) as e:
            row["error"] = f"{path}: {e}"
            rows.append(row)
            continue
        iou = s.get("seg_iou", {})
        safety = s.get("safety", {})
        row.update({
            "steps": s.get("steps"),
            "ap50": s.get("ap50", {}).get("value"),
            "ap70": s.get("ap70", {}).get("value"),
            "iou_vehicle": iou.get("vehicle", {}).get("iou"),
            "iou_road": iou.get("road", {}).get("iou"),
            "iou_lane": iou.get("lane", {}).get("iou"),
            "kb_per_message": s.get("messages", {}).get("bytes_per_message_mean", 0) / 1024.0,
            "real_time_factor": s.get("real_time_factor"),
            "collisions": safety.get("collisions"),
            "hard_brakes": safety.get("hard_brakes"),
            "min_ttc_s": safety.get("min_ttc_s"),
        })
        if "error" in s:
            row["error"] = s["error"]
        rows.append(row)
with open(os.path.join(out, "table.json"), "w") as f:
    json.dump(rows, f, indent=2)
    f.write("\n")

def fmt(v, spec):
    return "-" if v is None else format(v, spec)

cols = [("method", "method", "s"), ("loss", "loss", ".1f"), ("steps", "steps", "d"),
        ("AP@0.5", "ap50", ".3f"), ("AP@0.7", "ap70", ".3f"),
        ("IoU veh", "iou_vehicle", ".3f"), ("IoU road", "iou_road", ".3f"),
        ("IoU lane", "iou_lane", ".3f"), ("KB/msg", "kb_per_message", ".1f"),
        ("rtf", "real_time_factor", ".3f"), ("collisions", "collisions", "d"),
        ("hard brakes", "hard_brakes", "d"), ("min TTC s", "min_ttc_s", ".2f")]
lines = ["| " + " | ".join(c[0] for c in cols) + " | note |",
         "|" + "---|" * (len(cols) + 1)]
for r in rows:
    cells = [fmt(r.get(k), spec) for _, k, spec in cols]
    lines.append("| " + " | ".join(cells) + " | " + r.get("error", "") + " |")
with open(os.path.join(out, "table.md"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
echo "wrote $out/table.md and $out/table.json"
