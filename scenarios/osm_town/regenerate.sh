#!/usr/bin/env bash
# Regenerates osm_town: town.osm from make_osm_extract.py (a made-up town, stdlib
# Python, deterministic), then the scenario with `coopsim scenario import-osm`
# (netconvert + polyconvert + randomTrips.py). Output is byte-identical for the same
# inputs; run from anywhere after building coopsim. The tools' logs are removed: they
# are for failed imports, not part of the scenario.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
coopsim="${COOPSIM:-$here/../../build/release/bin/coopsim}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
python3 "$here/make_osm_extract.py" > "$here/town.osm"
"$coopsim" scenario import-osm "$here/town.osm" --out "$here" --cav-rate 0.3 \
  --demand 1800 --duration-steps 600 --seed 42
rm -f "$here"/*.log
