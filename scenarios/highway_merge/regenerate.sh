#!/usr/bin/env bash
# Regenerates highway_merge from its sources (nodes, edges, connections, make_routes.py)
# with SUMO's netconvert; the generated-on header comment is removed for stable diffs.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files highway_merge.nod.xml --edge-files highway_merge.edg.xml \
  --connection-files highway_merge.con.xml --output-file highway_merge.net.xml \
  --offset.disable-normalization true --no-turnarounds true
sed -i '/<!-- generated on/,/-->/d' highway_merge.net.xml
python3 make_routes.py > highway_merge.rou.xml
