#!/usr/bin/env python3
"""Writes intersection.rou.xml: turning flows from every arm, 5 CAV cars, and a
pre-fill of queued vehicles on each approach so step 0 already has traffic."""
arms = {"N": ("N2C", "C2N"), "S": ("S2C", "C2S"), "E": ("E2C", "C2E"), "W": ("W2C", "C2W")}
# Right-hand traffic: from each arm, right / straight / left exits.
turns = {"N": ("W", "S", "E"), "S": ("E", "N", "W"), "E": ("N", "W", "S"), "W": ("S", "E", "N")}
share = (0.25, 0.55, 0.20)       # right, straight, left
veh_per_hour_per_arm = 540       # 2160 veh/h in total: a busy signalised crossing
out = ['<?xml version="1.0" encoding="UTF-8"?>', "<routes>"]
for a, (inc, _) in arms.items():
    for t, s in zip(turns[a], share):
        out.append(f'    <route id="r_{a}{t}" edges="{inc} {arms[t][1]}"/>')
# Sorted by departure, as SUMO requires: pre-fill and cav0 at 0 s, the flows from 0 s,
# the remaining CAVs one second apart.
# Pre-fill: vehicles already on each approach at time 0 (queue at the lights).
for a in arms:
    for k in range(6):
        t = turns[a][k % 3]
        lane = 0 if t == turns[a][0] else 1
        out.append(f'    <vehicle id="fill_{a}{k}" type="mixed" route="r_{a}{t}" depart="0.00" '
                   f'departLane="{lane}" departPos="{280 - 22 * k - 40 * (k % 2):.2f}" departSpeed="0.00"/>')
# CAVs: cars at the far end of the arms, crossing (straight or left) within the run.
cavs = [("cav0", "W", "E"), ("cav1", "S", "N"), ("cav2", "E", "W"), ("cav3", "N", "E"), ("cav4", "S", "W")]
def cav(i):
    vid, a, t = cavs[i]
    out.append(f'    <vehicle id="{vid}" type="car" route="r_{a}{t}" depart="{i:.2f}" departLane="best" '
               f'departPos="{20 + 30 * i:.2f}" departSpeed="max"/>')
cav(0)
for a in arms:
    for t, s in zip(turns[a], share):
        out.append(f'    <flow id="f_{a}{t}" type="mixed" route="r_{a}{t}" begin="0.00" end="60.00" '
                   f'vehsPerHour="{veh_per_hour_per_arm * s:.2f}" departLane="best" departSpeed="max"/>')
for i in range(1, len(cavs)):
    cav(i)
out.append("</routes>")
print("\n".join(out))
