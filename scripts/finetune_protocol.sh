#!/usr/bin/env bash
# One epoch of training per method under the stage-3 settings (weights/README.md, "How
# the shipped weights were trained" and "The other baselines") on the protocol datasets
# of scripts/make_protocol_data.sh DATA, under this tree's rules: the scene GT rule,
# <= 4 partners, the validity-masked int8 message, 0.8 m lane masks. Warm-up 300 steps
# then cosine to x 0.01, AdamW, all 4610 training samples (seed 42) x 1 epoch, no
# augmentation (at this budget it cost more than it gave: weights/README.md),
# validation on 120 samples of seed 7, 1 thread, seed 42.
#   FROM a folder: each method starts from FROM/<method>.pt (stage 3: the commit-0120451
#     weights; every tensor in the warm group, lr 0.002 x warm_lr_scale 0.1 = 2e-4).
#   FROM a file: every method starts from it (the other baselines: the stage-2
#     fcooper; the copied tensors at 2e-4, the method's new fusion module at 0.002).
# disconet distils from TEACHER (default weights/early.pt). A killed training resumes
# (--resume) from OUT.train/last.pt; a finished one (OUT.done) is skipped.
# Usage: scripts/finetune_protocol.sh DATA FROM WORK [METHOD...]   (COOPSIM=binary,
#        TEACHER=early checkpoint)
set -euo pipefail
usage="usage: finetune_protocol.sh DATA FROM WORK [METHOD...]"
data=${1:?$usage}
from=${2:?$usage}
work=${3:?$usage}
shift 3
methods=("$@")
[ ${#methods[@]} -eq 0 ] && methods=(none early fcooper core core_norecon)
coopsim=${COOPSIM:-build/release/bin/coopsim}
teacher=${TEACHER:-weights/early.pt}
mkdir -p "$work"
roots=()
for s in urban_grid intersection highway_merge town; do
  roots+=(--data "$data/train/$s" --val-data "$data/val/$s")
done
for m in "${methods[@]}"; do
  out="$work/$m.pt"
  [ -f "$out.done" ] && continue
  init="$from"
  [ -d "$from" ] && init="$from/$m.pt"
  start=(--init-from "$init")
  [ -f "$out.train/last.pt" ] && start=(--resume)
  extra=()
  [ "$m" = disconet ] && extra=(--distill-from "$teacher")
  "$coopsim" train "${roots[@]}" --max-val-samples 120 --threads 1 --seed 42 --quiet \
    --method "$m" --out "$out" --epochs 1 --max-samples 0 --no-augment "${start[@]}" \
    "${extra[@]}" 2>&1 | tee "$work/$m.log"
  touch "$out.done"
done
