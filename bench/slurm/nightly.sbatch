#!/bin/bash
# The nightly benchmark matrix as a Slurm job array: each array task runs one shard
# of the matrix (`coopsim bench` reads SLURM_ARRAY_TASK_ID / _MIN / _COUNT) into a store
# of its own, then the merge step (the same script with "merge", submitted with a
# dependency on the array) joins the shard stores into the persistent store, where the
# merged night is compared with the previous one (report.md, junit.xml, exit 1 on a
# regression). bench/slurm/submit_nightly.sh submits both.
#
#   jid=$(sbatch --parsable --array=1-3 bench/slurm/nightly.sbatch)
#   sbatch --dependency=afterany:$jid --export=ALL,ARRAY_JOB_ID=$jid bench/slurm/nightly.sbatch merge
#
# Settings (environment, exported by sbatch): COOPSIM (the coopsim binary; default
# build/release/bin/coopsim), MATRIX (bench/nightly.yaml), BENCH_DIR (runs/bench-slurm:
# shards/<array job id>/, the merged store bench.sqlite and report/), JOBS (run cells
# at once per task; default the task's CPUs).
#SBATCH --job-name=coopsim-nightly
#SBATCH --array=1-3
#SBATCH --cpus-per-task=2
#SBATCH --time=01:00:00
#SBATCH --output=coopsim-nightly-%A_%a.out
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"
COOPSIM=${COOPSIM:-build/release/bin/coopsim}
MATRIX=${MATRIX:-bench/nightly.yaml}
BENCH_DIR=${BENCH_DIR:-runs/bench-slurm}
JOBS=${JOBS:-${SLURM_CPUS_PER_TASK:-1}}

if [ "${1:-}" = merge ]; then
  array=${ARRAY_JOB_ID:?the merge step needs ARRAY_JOB_ID, the id of the array job}
  shards=("$BENCH_DIR/shards/$array"/shard*.sqlite)
  [ -e "${shards[0]}" ] || { echo "no shard stores in $BENCH_DIR/shards/$array" >&2; exit 1; }
  exec "$COOPSIM" bench merge "$BENCH_DIR/bench.sqlite" "${shards[@]}" \
    --out-report "$BENCH_DIR/report/$array"
fi

array=${SLURM_ARRAY_JOB_ID:?run as an array job: sbatch --array=1-N}
dir="$BENCH_DIR/shards/$array"
mkdir -p "$dir"
exec "$COOPSIM" bench "$MATRIX" --jobs "$JOBS" --no-progress \
  --store "$dir/shard${SLURM_ARRAY_TASK_ID}.sqlite" --out "$dir/out${SLURM_ARRAY_TASK_ID}"
