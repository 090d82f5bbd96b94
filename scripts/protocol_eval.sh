#!/usr/bin/env bash
# The held-out evaluation of the shipped weights (weights/README.md "Evaluation"):
# every method on the test seeds (101, 102, 103) of the four trained scenarios, and on
# the same seeds of osm_town, a scenario never trained on; every CAV as the ego in
# turn, <= 4 partners within 70 m (the training cap), AP with a bootstrap 95% interval
# over time steps. Rows go to weights/eval.json (keys <method>, <method>@osm_town);
# the core ratio sweep to weights/eval_ratio_sweep.json, the where2comm threshold sweep to
# weights/eval_where2comm_sweep.json, and the AP@0.7-vs-KB figure of every method to
# RUNS/ap70_vs_kb_methods.svg (docs/images/ in the README).
# Usage: scripts/protocol_eval.sh DATA [RUNS] [WEIGHTS]   (COOPSIM=binary, FRAMES=cap,
#        METHODS="none late ...", NO_SWEEP=1 (core ratios), NO_W2C_SWEEP=1 (where2comm
#        thresholds), W2C_THRESHOLDS="0 0.01 ...", EXTRA="more coopsim eval options")
set -euo pipefail
data=${1:?usage: protocol_eval.sh DATA [RUNS] [WEIGHTS]}
runs=${2:-runs/protocol_eval}
weights=${3:-weights}
coopsim=${COOPSIM:-build/release/bin/coopsim}
frames=${FRAMES:-900}
trained=() unseen=()
for seed in 101 102 103; do
  for s in urban_grid intersection highway_merge town; do trained+=(--data "$data/test_s$seed/$s"); done
  unseen+=(--data "$data/test_s$seed/osm_town")
done
E=(--split test --egos all --threads 1 --bootstrap 1000 --png-frames 2 --max-frames "$frames")
# shellcheck disable=SC2206
E+=(${EXTRA:-})
mkdir -p "$runs"
eval_one() {  # method key out roots...
  local m=$1 key=$2 out=$3
  shift 3
  local w=$m
  [ "$m" = late ] && w=none
  "$coopsim" eval "$@" "${E[@]}" --method "$m" --weights "$weights/$w.pt" --out "$out" \
    --append-to "$weights/eval.json" --append-key "$key"
}
methods=${METHODS:-none late early fcooper core core_norecon attfuse v2vnet disconet where2comm}
for m in $methods; do
  eval_one "$m" "$m" "$runs/$m" "${trained[@]}"
  eval_one "$m" "$m@osm_town" "$runs/${m}_osm_town" "${unseen[@]}"
done
if [ -z "${NO_SWEEP:-}" ]; then
  sweep() {  # key out extra-options...
    local key=$1 out=$2
    shift 2
    "$coopsim" eval "${trained[@]}" "${E[@]}" --method core --weights "$weights/core.pt" "$@" \
      --out "$runs/$out" --append-to "$weights/eval_ratio_sweep.json" --append-key "$key"
  }
  sweep core_fp16_ratio_1.0 sweep_fp16_1.0 --ratio 1.0 --config core_model/configs/fp16_message.yaml
  for r in 1.0 0.81 0.5 0.3 0.15; do sweep "core_ratio_$r" "sweep_$r" --ratio "$r"; done
  "$coopsim" eval --plot-sweep "$weights/eval_ratio_sweep.json" --out "$runs"  # ap_vs_kb.png
fi
if [ -z "${NO_W2C_SWEEP:-}" ]; then
  for t in ${W2C_THRESHOLDS:-0 0.003 0.01 0.03 0.1 0.3}; do
    "$coopsim" eval "${trained[@]}" "${E[@]}" --method where2comm --weights "$weights/where2comm.pt" \
      --confidence-threshold "$t" --out "$runs/w2c_sweep_$t" \
      --append-to "$weights/eval_where2comm_sweep.json" --append-key "where2comm_threshold_$t"
  done
fi
sweeps=()
for f in "$weights/eval_ratio_sweep.json" "$weights/eval_where2comm_sweep.json"; do
  [ -f "$f" ] && sweeps+=(--with-sweep "$f")
done
"$coopsim" eval --plot-methods "$weights/eval.json" "${sweeps[@]}" --out "$runs"
