#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time over its committed seed corpus (ctest's
# fuzz.<name> tests, tests/fuzz/fuzz_tests.cmake). Exit 0: no finding; 77: skipped
# (no fuzz build: printed why); anything else: a crash, leak, timeout or out-of-memory,
# whose input is left in build/fuzz/artifacts/<name>/ (tests/fuzz/README.md).
#   usage: run_fuzzer.sh FUZZ_BUILD_DIR NAME SOURCE_DIR
# COOPSIM_FUZZ_SECONDS (default 20) sets the time per target; COOPSIM_FUZZ_SEED (default
# 1) the mutation seed. CI's seed is fixed so that a commit's verdict does not depend on
# the draw: a new finding by a random seed (COOPSIM_FUZZ_SEED=0, libFuzzer picks) is for
# longer exploratory runs, and its input goes into the committed corpus with the fix.
set -euo pipefail
build="$1" name="$2" source="$3"
bin="$build/bin/fuzz_$name"
if [ ! -x "$bin" ]; then
  echo "fuzz.$name skipped: no $bin (the fuzz.build test builds the fuzz preset with clang;" \
       "COOPSIM_FUZZ=0 turned it off, or it has not run)"
  exit 77
fi
seeds="$source/tests/fuzz/corpus/$name"
# New inputs go to the build tree's corpus (the first folder), never into the committed
# seeds; the committed ones are all run first, so an old crash fails at once.
work="$build/corpus/$name"
artifacts="$build/artifacts/$name"
mkdir -p "$work" "$artifacts"
exec "$bin" -max_total_time="${COOPSIM_FUZZ_SECONDS:-20}" -seed="${COOPSIM_FUZZ_SEED:-1}" -rss_limit_mb=2048 -timeout=10 \
  -max_len=65536 -error_exitcode=1 -timeout_exitcode=1 -print_final_stats=1 -artifact_prefix="$artifacts/" "$work" "$seeds"
