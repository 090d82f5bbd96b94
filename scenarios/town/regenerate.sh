#!/usr/bin/env bash
# Regenerates the town scenario from town.osm with SUMO's own OSM importers:
# netconvert (roads: internal junction lanes, multi-lane edges, the roundabout) and
# polyconvert (buildings with their height / building:levels tags as params), then
# randomTrips.py for the traffic. Generated-on header comments are removed so the
# committed files only change when town.osm or this script does.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
strip() { sed -i '/<!-- generated on/,/-->/d' "$@"; }

netconvert --osm-files town.osm --output-file town.net.xml \
  --roundabouts.guess true --junctions.join true --junctions.corner-detail 5 \
  --tls.guess-signals true --no-turnarounds true --geometry.remove true \
  --keep-edges.by-vclass passenger --remove-edges.isolated true \
  --output.street-names true --seed 42
polyconvert --osm-files town.osm --net-file town.net.xml --output-file town.poly.xml \
  --type-file "$SUMO_HOME/data/typemap/osmPolyconvert.typ.xml" \
  --osm.keep-full-type true --all-attributes true
rt="$SUMO_HOME/tools/randomTrips.py"
# CAVs: five cars from 0 s, on trips that cross the town; then a pre-fill at random
# positions and the background flow (mixed vTypes from town.vtypes.add.xml).
python3 "$rt" -n town.net.xml -o town.cavs.trips.xml --seed 43 -b 0 -e 5 -p 1 --prefix cav --validate \
  --min-distance 380 --trip-attributes 'type="car" departLane="best" departSpeed="max"'
python3 "$rt" -n town.net.xml -o town.fill.trips.xml --seed 44 -b 0 -e 3 -p 0.12 --prefix fill --validate \
  --random-departpos --trip-attributes 'type="mixed" departLane="best" departSpeed="max"'
python3 "$rt" -n town.net.xml -o town.traffic.trips.xml --seed 42 -b 0 -e 60 --insertion-rate 1800 \
  --prefix veh --validate --fringe-factor 5 --min-distance 150 \
  --trip-attributes 'type="mixed" departLane="best" departSpeed="max"'
strip town.net.xml town.poly.xml town.cavs.trips.xml town.fill.trips.xml town.traffic.trips.xml
rm -f routes.rou.xml routes.rou.alt.xml  # randomTrips --validate intermediates
