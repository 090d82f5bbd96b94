#!/usr/bin/env python3
"""Writes highway_merge.rou.xml: main-line, ramp and westbound flows, 5 CAV cars and
a pre-fill spread along both carriageways so step 0 already has free-flowing traffic."""
routes = {"main": "main_in accel main_out", "ramp": "ramp accel main_out", "west": "west"}
flows = {"main": 2000, "ramp": 500, "west": 1500}  # veh/h
out = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
for rid, edges in routes.items():
    out.append(f'    <route id="r_{rid}" edges="{edges}"/>')
# Pre-fill (sorted by departure: everything at 0 s first). Density of the flows above
# at ~30 m/s is ~20 veh/km per carriageway: one vehicle per lane every ~150 m.
k = 0
for rid, edge_len, lanes in (("main", 700.0, 3), ("west", 1700.0, 3)):
    for lane in range(lanes):
        pos = 40.0 + 50.0 * lane
        while pos < edge_len - 20.0:
            out.append(f'    <vehicle id="fill{k}" type="mixed" route="r_{rid}" depart="0.00" '
                       f'departLane="{lane}" departPos="{pos:.2f}" departSpeed="max"/>')
            k += 1
            pos += 150.0
# CAVs: four cars on the main line (one from the ramp), departing 1 s apart.
cavs = [("cav0", "main", 1), ("cav1", "ramp", 0), ("cav2", "main", 2), ("cav3", "main", 0),
        ("cav4", "main", 1)]
def cav(i):
    vid, rid, lane = cavs[i]
    out.append(f'    <vehicle id="{vid}" type="car" route="r_{rid}" depart="{i:.2f}" departLane="{lane}" '
               f'departSpeed="max"/>')
cav(0)
for rid, vph in flows.items():
    out.append(f'    <flow id="f_{rid}" type="mixed" route="r_{rid}" begin="0.00" end="60.00" '
               f'vehsPerHour="{vph:.2f}" departLane="best" departSpeed="max"/>')
for i in range(1, len(cavs)):
    cav(i)
out.append("</routes>")
print("\n".join(out))
