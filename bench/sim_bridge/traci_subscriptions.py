#!/usr/bin/env python3
"""The Python-traci baseline for bridge_bench.sh: the same work as `coopsim bridge`
with SUMO's own client: the simulation subscribed to time and departed/arrived/
colliding ids; every vehicle, at departure, subscribed to the five per-step variables
and asked once for its type, length, width and height."""
import contextlib
import subprocess
import sys
import time

import sumolib

import traci
import traci.constants as tc

cfg, steps, seed = sys.argv[1], int(sys.argv[2]), sys.argv[3]
VARS = [tc.VAR_POSITION3D, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LANE_ID, tc.VAR_SLOPE]
start = time.perf_counter()
# Launch and connect like coopsim does (poll every 50 ms): traci.start() sleeps 1 s
# between connection attempts, which would charge Python for a fixed wait.
port = sumolib.miscutils.getFreeSocketPort()
proc = subprocess.Popen(["sumo", "-c", cfg, "--remote-port", str(port), "--seed", seed,
                         "--step-length", "0.1", "--collision.action", "warn",
                         "--collision.check-junctions", "true", "--no-step-log", "true",
                         "--verbose", "false", "--duration-log.disable", "true"],
                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
with contextlib.redirect_stdout(sys.stderr):
    conn = traci.connect(port, numRetries=600, proc=proc, waitBetweenRetries=0.05)
conn.simulation.subscribe([tc.VAR_TIME, tc.VAR_DEPARTED_VEHICLES_IDS,
                           tc.VAR_ARRIVED_VEHICLES_IDS, tc.VAR_COLLIDING_VEHICLES_IDS])
static = {}
for _ in range(steps):
    conn.simulationStep()
    for vid in conn.simulation.getSubscriptionResults()[tc.VAR_DEPARTED_VEHICLES_IDS]:
        conn.vehicle.subscribe(vid, VARS)
        static[vid] = (conn.vehicle.getTypeID(vid), conn.vehicle.getLength(vid),
                       conn.vehicle.getWidth(vid), conn.vehicle.getHeight(vid))
    conn.vehicle.getAllSubscriptionResults()
conn.close()
proc.wait()
print(f"{time.perf_counter() - start:.3f} s, {len(static)} vehicles")
