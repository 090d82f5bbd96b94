#!/bin/bash
# Start-up cost of the two binaries side by side (apps/torch_forward.hpp): `coopsim`
# (no libtorch) for the commands that need no model, against `coopsim-torch` doing the
# same, and the hand-over of a model command (`coopsim run --help`, which execs
# coopsim-torch). Median and best of N whole-process runs each, interleaved so that
# machine noise hits all alike.
#   usage: startup_bench.sh <build/bin dir> [N]
set -euo pipefail
BIN=$1
N=${2:-15}
python3 - "$BIN" "$N" <<'PY'
import statistics, subprocess, sys, time
bin_dir, n = sys.argv[1], int(sys.argv[2])
cases = [
    ("coopsim version", [f"{bin_dir}/coopsim", "version"]),
    ("coopsim --help", [f"{bin_dir}/coopsim", "--help"]),
    ("coopsim world --help", [f"{bin_dir}/coopsim", "world", "--help"]),
    ("coopsim-torch version", [f"{bin_dir}/coopsim-torch", "version"]),
    ("coopsim run --help (exec)", [f"{bin_dir}/coopsim", "run", "--help"]),
]
times = {name: [] for name, _ in cases}
for _ in range(n):
    for name, cmd in cases:
        t = time.perf_counter()
        subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times[name].append(time.perf_counter() - t)
base = statistics.median(times["coopsim version"])
print(f"{'':28}{'median ms':>10}{'best ms':>9}{'x coopsim version':>19}")
for name, _ in cases:
    t = times[name]
    print(f"{name:28}{statistics.median(t) * 1e3:10.1f}{min(t) * 1e3:9.1f}"
          f"{statistics.median(t) / base:18.1f}x")
PY
