#!/bin/bash
# Steps per second of `coopsim bridge` (subscriptions, all vehicles) against `sumo`
# alone and against SUMO's Python traci with subscriptions: same scenario, same steps,
# one run each, wall time of the whole process (start-up included for all three).
#
# The scenario is generated deterministically into the build dir: a 7x7 netgenerate
# grid of 2-lane 200 m streets and randomTrips.py with a fixed seed inserting a
# vehicle every 0.5 s on routes of ~1.1 km (~150 s), ~300 vehicles on the road.
#   usage: bridge_bench.sh <coopsim binary> <scenario dir> [steps]
set -euo pipefail
COOPSIM=$1
DIR=$2
STEPS=${3:-3000}
SEED=42
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
export PYTHONPATH=$SUMO_HOME/tools${PYTHONPATH:+:$PYTHONPATH}
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$DIR"
cd "$DIR"
END_S=$(python3 -c "print($STEPS * 0.1)")
if [ ! -f grid.sumocfg ]; then
  netgenerate --grid --grid.number 7 --grid.length 200 --default.lanenumber 2 \
    --default.speed 13.89 --tls.guess true --seed $SEED -o grid.net.xml >/dev/null
  python3 "$SUMO_HOME/tools/randomTrips.py" -n grid.net.xml -r grid.rou.xml -o grid.trips.xml \
    --seed $SEED --begin 0 --end "$END_S" --period 0.5 --fringe-factor 5 \
    --min-distance 300 --validate >/dev/null
  cat > grid.sumocfg <<CFG
<configuration>
  <input><net-file value="grid.net.xml"/><route-files value="grid.rou.xml"/></input>
</configuration>
CFG
fi
now() { date +%s.%N; }

t0=$(now)
sumo -c grid.sumocfg --seed $SEED --step-length 0.1 --end "$END_S" \
  --collision.action warn --collision.check-junctions true --no-step-log true \
  --verbose false --duration-log.disable true >sumo_alone.log 2>&1
t1=$(now)
"$COOPSIM" bridge grid.sumocfg --steps "$STEPS" --seed $SEED --step-length 0.1 --out bridge_out \
  >bridge_stdout.log 2>&1
t2=$(now)
py_s=$(python3 "$HERE/traci_subscriptions.py" grid.sumocfg "$STEPS" $SEED 2>py_traci.log)

python3 - "$t0" "$t1" "$t2" "$py_s" "$STEPS" bridge_out/summary.json <<'PY'
import json, sys
t0, t1, t2, py_s, steps = map(float, sys.argv[1:6])
s = json.load(open(sys.argv[6]))
sumo_s, bridge_s = t1 - t0, t2 - t1
rate = lambda t: steps / t
print(f"scenario: {int(steps)} steps of 0.1 s, vehicles seen {s['vehicles_seen']}, "
      f"max concurrent {s['max_concurrent']}")
print(f"sumo alone        {sumo_s:7.2f} s  {rate(sumo_s):8.1f} steps/s  1.00x")
print(f"coopsim bridge    {bridge_s:7.2f} s  {rate(bridge_s):8.1f} steps/s  "
      f"{sumo_s / bridge_s:.2f}x of sumo alone (TraCI time {s['traci_time_s']:.2f} s)")
print(f"python traci+subs {py_s:7.2f} s  {rate(py_s):8.1f} steps/s  {sumo_s / py_s:.2f}x of sumo alone")
print(f"coopsim bridge / python traci: {py_s / bridge_s:.2f}x")
PY
