#!/bin/bash
# Submits the nightly matrix as a SHARDS-task array plus its merge step:
#   bench/slurm/submit_nightly.sh [SHARDS (default 3)] [extra sbatch options...]
# Prints the two job ids ("array <id> merge <id>"); the merge's report lands in
# $BENCH_DIR/report/<array id>/ (BENCH_DIR default runs/bench-slurm).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
shards=${1:-3}
shift || true
array=$(sbatch --parsable --array=1-"$shards" "$@" "$here/nightly.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterany:"$array" --export=ALL,ARRAY_JOB_ID="$array" \
  --job-name=coopsim-nightly-merge --output=coopsim-nightly-merge-%j.out "$@" \
  "$here/nightly.sbatch" merge)
echo "array $array merge ${merge%%;*}"
