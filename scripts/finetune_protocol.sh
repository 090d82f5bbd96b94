#!/usr/bin/env bash
# Stage 3 of the shipped weights (weights/README.md, "How the shipped weights were
# trained"): every method fine-tuned from its own checkpoint in FROM (the commit-0120451
# weights) on the protocol datasets of scripts/make_protocol_data.sh DATA, under this
# tree's rules: the scene GT rule, <= 4 partners, the validity-masked int8 message,
# 0.8 m lane masks. --init-from the same method puts every tensor in the warm group
# (lr 0.002 x warm_lr_scale 0.1 = 2e-4), warm-up 300 steps then cosine to x 0.01, AdamW,
# all 4610 training samples (seed 42) x 1 epoch, no augmentation (at this budget it cost
# more than it gave: weights/README.md), validation on seed 7, 1 thread, seed 42.
# A killed training resumes (--resume) from OUT.train/last.pt.
# Usage: scripts/finetune_protocol.sh DATA FROM WORK [METHOD...]   (COOPSIM=binary)
set -euo pipefail
data=${1:?usage: finetune_protocol.sh DATA FROM WORK [METHOD...]}
from=${2:?usage: finetune_protocol.sh DATA FROM WORK [METHOD...]}
work=${3:?usage: finetune_protocol.sh DATA FROM WORK [METHOD...]}
shift 3
methods=("$@")
[ ${#methods[@]} -eq 0 ] && methods=(none early fcooper core core_norecon)
coopsim=${COOPSIM:-build/release/bin/coopsim}
mkdir -p "$work"
roots=()
for s in urban_grid intersection highway_merge town; do
  roots+=(--data "$data/train/$s" --val-data "$data/val/$s")
done
for m in "${methods[@]}"; do
  out="$work/$m.pt"
  [ -f "$out.done" ] && continue
  start=(--init-from "$from/$m.pt")
  [ -f "$out.train/last.pt" ] && start=(--resume)
  "$coopsim" train "${roots[@]}" --max-val-samples 120 --threads 1 --seed 42 --quiet \
    --method "$m" --out "$out" --epochs 1 --max-samples 0 --no-augment "${start[@]}"
  touch "$out.done"
done
