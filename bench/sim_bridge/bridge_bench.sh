#!/bin/bash
# Steps per second of `coopsim bridge` (subscriptions, all vehicles) against `sumo`
# alone and against SUMO's Python traci with subscriptions: same scenario, same steps,
# one run each, wall time of the whole process (start-up included for all), plus CPU
# seconds (user + sys of the process and the SUMO it reaps), which a busy shared
# machine distorts far less than wall time. "bridge, 9 vars/step" is
# `coopsim bridge --subscribe-static` (type and size subscribed every step instead of
# read once at departure), to show what that choice saves.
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
# "wall cpu" of a command (GNU time: elapsed, user + sys including reaped children);
# the command's own output goes to the log named first.
timed() {
  local log=$1
  shift
  /usr/bin/time -f "%e %U %S" -o timing.txt "$@" >"$log" 2>&1
  awk '{print $1, $2 + $3}' timing.txt
}

sumo_t=$(timed sumo_alone.log sumo -c grid.sumocfg --seed $SEED --step-length 0.1 --end "$END_S" \
  --collision.action warn --collision.check-junctions true --no-step-log true \
  --verbose false --duration-log.disable true --no-warnings true)
bridge_t=$(timed bridge_stdout.log "$COOPSIM" bridge grid.sumocfg --steps "$STEPS" --seed $SEED --step-length 0.1 \
  --out bridge_out)
bridge9_t=$(timed bridge9_stdout.log "$COOPSIM" bridge grid.sumocfg --steps "$STEPS" --seed $SEED \
  --step-length 0.1 --subscribe-static --out bridge9_out)
py_t=$(timed py_traci.log python3 "$HERE/traci_subscriptions.py" grid.sumocfg "$STEPS" $SEED)

python3 - "$STEPS" bridge_out/summary.json "$sumo_t" "$bridge_t" "$py_t" "$bridge9_t" <<'PY'
import json, sys
steps = float(sys.argv[1])
s = json.load(open(sys.argv[2]))
(sw, sc), (bw, bc), (pw, pc), (nw, nc) = (map(float, a.split()) for a in sys.argv[3:7])
print(f"scenario: {int(steps)} steps of 0.1 s, vehicles seen {s['vehicles_seen']}, "
      f"max concurrent {s['max_concurrent']}")
print(f"{'':20}{'wall s':>8}{'steps/s':>10}{'ratio':>8}{'CPU s':>8}{'CPU ratio':>11}")
for name, w, c in (("sumo alone", sw, sc), ("coopsim bridge", bw, bc),
                   ("bridge, 9 vars/step", nw, nc), ("python traci+subs", pw, pc)):
    print(f"{name:20}{w:8.2f}{steps / w:10.1f}{sw / w:7.2f}x{c:8.2f}{sc / c:10.2f}x")
print(f"inside the bridge run: coopsim {s['coopsim_cpu_s']:.2f} s CPU, SUMO {s['sumo_cpu_s']:.2f} s CPU "
      f"(SUMO alone {sc:.2f} s): SUMO's TraCI server work is the gap")
print(f"coopsim bridge vs python traci: {pw / bw:.2f}x faster (wall), {pc / bc:.2f}x (CPU)")
PY
