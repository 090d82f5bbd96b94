#!/usr/bin/env bash
# Regenerates the intersection scenario from its sources (nodes, edges, make_routes.py)
# with SUMO's netconvert. The header comment netconvert writes (date, paths) is removed
# so the committed files only change when the sources do.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files intersection.nod.xml --edge-files intersection.edg.xml \
  --output-file intersection.net.xml --offset.disable-normalization true \
  --no-turnarounds true --junctions.corner-detail 5 --tls.default-type static
sed -i '/<!-- generated on/,/-->/d' intersection.net.xml
python3 make_routes.py > intersection.rou.xml
