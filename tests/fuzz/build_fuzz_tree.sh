#!/usr/bin/env bash
# Configures (once) and builds the fuzz tree (preset fuzz: clang, libFuzzer, ASan +
# UBSan) that the fuzz.<name> tests run: ctest's fuzz.build fixture, so that only the
# test command pays for it and the main job's command does not. Exit 77 (skipped, with
# the reason) when COOPSIM_FUZZ=0 or clang is missing; the fuzz tests then skip too.
#   usage: build_fuzz_tree.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if [ "${COOPSIM_FUZZ:-1}" = 0 ]; then
  echo "fuzz.build skipped: COOPSIM_FUZZ=0"
  exit 77
fi
if ! command -v clang++ > /dev/null; then
  echo "fuzz.build skipped: no clang++ (scripts/install.sh installs clang and libclang-rt-14-dev)"
  exit 77
fi
if [ ! -f build/fuzz/build.ninja ]; then
  cmake --preset fuzz > /dev/null
fi
cmake --build --preset fuzz -j "${COOPSIM_JOBS:-2}"
