#!/usr/bin/env python3
"""64 CAVs for `coopsim stress` on city_500's net: all depart at t = 0, three to an edge
60 m apart, on the edges nearest the city centre, ordered by distance from it (so the
first N of them are one group within talking range for every N). Each drives its own
seeded trip across the city. Deterministic; run from anywhere."""
import math
import os
import random
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import sumolib  # noqa: E402

COUNT, PER_EDGE, POSITIONS_M = 64, 3, (30.0, 90.0, 150.0)
net = sumolib.net.readNet(os.path.join(here, "..", "city_500", "city_500.net.xml"))
edges = [e for e in net.getEdges() if e.getFunction() == "" and e.allows("passenger")]
(xmin, ymin), (xmax, ymax) = net.getBoundary()[:2], net.getBoundary()[2:]
cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2


def centre_distance(e):
    (x0, y0), (x1, y1) = e.getFromNode().getCoord(), e.getToNode().getCoord()
    return math.hypot((x0 + x1) / 2 - cx, (y0 + y1) / 2 - cy), e.getID()


edges.sort(key=centre_distance)
rng = random.Random(64)
lines = []
for i in range(COUNT):
    e = edges[i // PER_EDGE]
    pos = min(POSITIONS_M[i % PER_EDGE], e.getLength() - 5.0)
    while True:
        to = rng.choice(edges[len(edges) // 2:])  # an edge far from the centre
        if to.getID() != e.getID():
            break
    lines.append(
        f'    <trip id="cav{i}" depart="0.00" from="{e.getID()}" to="{to.getID()}" type="car" '
        f'departLane="best" departSpeed="max" departPos="{pos:.2f}"/>')
with open(os.path.join(here, "city_500_stress.cavs.trips.xml"), "w") as f:
    f.write('<?xml version="1.0" encoding="UTF-8"?>\n<!-- make_cavs.py: 64 CAVs at t = 0, '
            'three to an edge, nearest the centre first. -->\n<routes>\n')
    f.write("\n".join(lines) + "\n</routes>\n")
