#!/usr/bin/env bash
# A from-scratch training of every method with this tree's trainer (weights/README.md, "The
# retraining that did not beat them"; the shipped weights are scripts/finetune_protocol.sh), on the datasets of
# scripts/make_protocol_data.sh DIR. Two stages, the same budget for every method:
#   stage 1  none from scratch, 3000 training samples x 1 epoch
#   stage 2  every method (none included) from stage-1 none.pt (--init-from: encoder
#            and heads at lr x train.warm_lr_scale, new fusion modules at full lr),
#            every training sample (4610) x 1 epoch, model selection on the validation seed (seed 7)
# AdamW, warm-up + cosine, flip/rotation/scale augmentation, <= 4 partners, 1 thread,
# seed 42. Each training resumes (--resume) when its OUT.train/ exists, so a killed
# run continues where it stopped. Usage: scripts/train_protocol.sh DATA WORK [METHOD...]
set -euo pipefail
data=${1:?usage: train_protocol.sh DATA WORK [METHOD...]}
work=${2:?usage: train_protocol.sh DATA WORK [METHOD...]}
shift 2
methods=("$@")
[ ${#methods[@]} -eq 0 ] && methods=(none early fcooper core core_norecon)
coopsim=${COOPSIM:-build/release/bin/coopsim}
mkdir -p "$work"
train_roots=() val_roots=()
for s in urban_grid intersection highway_merge town; do
  train_roots+=(--data "$data/train/$s")
  val_roots+=(--val-data "$data/val/$s")
done
common=("${train_roots[@]}" "${val_roots[@]}" --max-val-samples 120 --threads 1 --seed 42 --quiet)
resume_flag() { [ -d "$1.train" ] && echo --resume || true; }

stage1="$work/none_stage1.pt"
if [ ! -f "$stage1.done" ]; then
  "$coopsim" train "${common[@]}" --method none --out "$stage1" --epochs 1 --max-samples 3000 \
    $(resume_flag "$stage1")
  touch "$stage1.done"
fi
for m in "${methods[@]}"; do
  out="$work/$m.pt"
  [ -f "$out.done" ] && continue
  "$coopsim" train "${common[@]}" --method "$m" --out "$out" --epochs 1 --max-samples 0 \
    $(if [ -d "$out.train" ]; then echo --resume; else echo --init-from "$stage1"; fi)
  touch "$out.done"
done
