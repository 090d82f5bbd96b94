#!/usr/bin/env bash
# The CORE paper's other baselines (issue 17: attfuse, v2vnet, disconet, where2comm)
# under the shipped weights' budget (weights/README.md, "The other baselines"): every
# network sees 11,810 training samples in all, like each shipped method (stage 1 2400 +
# stage 2 4800 + stage 3 4610). Each starts from FROM/fcooper.pt, the commit-0120451
# stage-2 fcooper (the one backbone, message codec and heads, trained with F-Cooper's
# parameter-free max fusion), and trains one epoch with the stage-3 settings of
# scripts/finetune_protocol.sh, which does the work.
# Usage: scripts/train_baselines.sh DATA FROM WORK [METHOD...]   (COOPSIM=binary,
#        TEACHER=early checkpoint for disconet, default weights/early.pt)
set -euo pipefail
usage="usage: train_baselines.sh DATA FROM WORK [METHOD...]"
data=${1:?$usage}
from=${2:?$usage}
work=${3:?$usage}
shift 3
[ $# -eq 0 ] && set -- attfuse v2vnet disconet where2comm
[ -f "$from/fcooper.pt" ] || { echo "train_baselines.sh: $from/fcooper.pt not found" >&2; exit 1; }
exec "$(dirname "$0")/finetune_protocol.sh" "$data" "$from/fcooper.pt" "$work" "$@"
