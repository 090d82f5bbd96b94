#!/usr/bin/env bash
# Model selection on the validation seed only (weights/README.md, "Model selection"):
# 400 strided ego-frames of seed 7 of the four trained scenarios, every CAV as the ego,
# 200 bootstrap replicates; rows go to WEIGHTS/val_selection.json under KEY_<method>
# (before_ / after_ for a checkpoint before and after a training stage).
# Usage: scripts/val_selection.sh DATA WEIGHTS KEY METHOD...   (COOPSIM=binary, RUNS=dir)
set -euo pipefail
usage="usage: val_selection.sh DATA WEIGHTS KEY METHOD..."
data=${1:?$usage}
weights=${2:?$usage}
key=${3:?$usage}
shift 3
[ $# -gt 0 ] || { echo "$usage" >&2; exit 2; }
coopsim=${COOPSIM:-build/release/bin/coopsim}
runs=${RUNS:-runs/val_selection}
roots=()
for s in urban_grid intersection highway_merge town; do roots+=(--data "$data/val/$s"); done
for m in "$@"; do
  w=$m
  [ "$m" = late ] && w=none
  "$coopsim" eval "${roots[@]}" --split val --egos all --threads 1 --bootstrap 200 \
    --max-frames 400 --method "$m" --weights "$weights/$w.pt" --out "$runs/${key}_$m" \
    --append-to weights/val_selection.json --append-key "${key}_$m"
done
