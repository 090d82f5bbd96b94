#!/usr/bin/env bash
# Regenerates urban_grid with coopsim's own generator (netgenerate + randomTrips.py).
# Output is byte-identical for the same seed; run from anywhere after building coopsim.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
coopsim="${COOPSIM:-$here/../../build/release/bin/coopsim}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
"$coopsim" scenario new --out "$here" --grid 5 --block-m 100 --lanes 2 \
  --building-height 8,30 --demand 2400 --duration-steps 600 --seed 42
