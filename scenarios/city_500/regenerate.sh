#!/usr/bin/env bash
# Regenerates city_500, the benchmark city: a 10 x 10 signalised grid of 200 m blocks
# with ~600 vehicles on the road at once (9000 veh/h), 3000 steps of 0.1 s. The SUMO
# speed benchmark (bench/sim_bridge/bridge_bench.sh) runs on it. Byte-identical for
# the same seed; run from anywhere after building coopsim.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
coopsim="${COOPSIM:-$here/../../build/release/bin/coopsim}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
"$coopsim" scenario new --out "$here" --grid 10 --block-m 200 --lanes 2 \
  --demand 9000 --duration-steps 3000 --seed 42
