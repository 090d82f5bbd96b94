#!/usr/bin/env bash
# The CORE paper's other baselines (issue 17: attfuse, v2vnet, disconet, where2comm),
# trained under the shipped weights' budget (weights/README.md, "The other baselines"):
# every network sees 11,810 training samples in all, like each shipped method
# (stage 1 2400 + stage 2 4800 + stage 3 4610). Each starts from FROM/fcooper.pt, the
# commit-0120451 stage-2 fcooper (stages 1 + 2: the one backbone, message codec and
# heads, with F-Cooper's parameter-free max fusion), and trains one epoch over all 4610
# training samples of seed 42 with the stage-3 settings: the copied tensors at
# lr 0.002 x warm_lr_scale 0.1, the new fusion module at 0.002, a 300-step warm-up then
# a cosine to x 0.01, AdamW, no augmentation, validation on 120 samples of seed 7,
# 1 thread, seed 42. disconet distils from TEACHER (default weights/early.pt, the
# shipped early fusion: DiscoNet's teacher is trained first). A killed training
# resumes from OUT.train/last.pt.
# Usage: scripts/train_baselines.sh DATA FROM WORK [METHOD...]   (COOPSIM=binary,
#        TEACHER=early checkpoint)
set -euo pipefail
usage="usage: train_baselines.sh DATA FROM WORK [METHOD...]"
data=${1:?$usage}
from=${2:?$usage}
work=${3:?$usage}
shift 3
methods=("$@")
[ ${#methods[@]} -eq 0 ] && methods=(attfuse v2vnet disconet where2comm)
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
  start=(--init-from "$from/fcooper.pt")
  [ -f "$out.train/last.pt" ] && start=(--resume)
  extra=()
  [ "$m" = disconet ] && extra=(--distill-from "$teacher")
  "$coopsim" train "${roots[@]}" --max-val-samples 120 --threads 1 --seed 42 --quiet \
    --method "$m" --out "$out" --epochs 1 --max-samples 0 --no-augment "${start[@]}" \
    "${extra[@]}" > "$work/$m.log" 2>&1
  touch "$out.done"
done
