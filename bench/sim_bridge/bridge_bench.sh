#!/bin/bash
# Whole-process wall time of `coopsim bridge` over both transports against `sumo`
# alone and against SUMO's own clients (C++ libtracicpp and Python traci, both with
# subscriptions): same scenario, same steps, one run each, start-up included for all,
# printed side by side as ratios to `sumo` alone. CPU seconds (user + sys of the
# process and the SUMO it reaps) are printed too: a busy shared machine distorts them
# far less than wall time.
#
# Every client does the same work: the simulation subscribed to time and departed /
# arrived / colliding ids; every vehicle subscribed at departure to position, angle,
# speed, lane and slope, and asked once for its type and size ("bridge socket, 9
# vars/step" subscribes type and size every step instead, to show what that saves).
#
#   usage: bridge_bench.sh <coopsim> <libtraci client> <scenario.yaml|.sumocfg> [steps]
# Default scenario: scenarios/city_500 (10 x 10 grid, ~600 vehicles at once).
set -euo pipefail
COOPSIM=$1
LIBTRACI=$2
SCENARIO=$3
STEPS=${4:-3000}
SEED=42
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
export PYTHONPATH=$SUMO_HOME/tools${PYTHONPATH:+:$PYTHONPATH}
HERE=$(cd "$(dirname "$0")" && pwd)
case "$SCENARIO" in
*.yaml) CFG=$(dirname "$SCENARIO")/$(sed -n 's/^sumocfg: *//p' "$SCENARIO") ;;
*) CFG=$SCENARIO ;;
esac
CFG=$(cd "$(dirname "$CFG")" && pwd)/$(basename "$CFG")
WORK=$(mktemp -d /tmp/coopsim-bridge-bench.XXXXXX)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
END_S=$(python3 -c "print($STEPS * 0.1)")

# "wall cpu" of a command (GNU time: elapsed, user + sys including reaped children);
# the command's own output goes to the log named first.
timed() {
  local log=$1
  shift
  /usr/bin/time -f "%e %U %S" -o timing.txt "$@" >"$log" 2>&1 || {
    echo "bridge_bench: $* failed, see $log:" >&2
    tail -5 "$log" >&2
    exit 1
  }
  awk '{print $1, $2 + $3}' timing.txt
}

sumo_t=$(timed sumo_alone.log sumo -c "$CFG" --seed $SEED --step-length 0.1 --end "$END_S" \
  --collision.action warn --collision.check-junctions true --no-step-log true \
  --verbose false --duration-log.disable true --no-warnings true)
libsumo_t=$(timed libsumo.log "$COOPSIM" bridge "$CFG" --steps "$STEPS" --seed $SEED \
  --step-length 0.1 --out libsumo_out)
socket_t=$(timed socket.log "$COOPSIM" bridge "$CFG" --steps "$STEPS" --seed $SEED \
  --step-length 0.1 --sumo-transport socket --out socket_out)
socket9_t=$(timed socket9.log "$COOPSIM" bridge "$CFG" --steps "$STEPS" --seed $SEED \
  --step-length 0.1 --sumo-transport socket --subscribe-static --out socket9_out)
libtraci_t=$(timed libtraci.log "$LIBTRACI" "$CFG" "$STEPS" $SEED)
py_t=$(timed py_traci.log python3 "$HERE/traci_subscriptions.py" "$CFG" "$STEPS" $SEED)

python3 - "$STEPS" libsumo_out/summary.json "$sumo_t" "$libsumo_t" "$socket_t" "$socket9_t" \
  "$libtraci_t" "$py_t" <<'PY'
import json, sys
steps = float(sys.argv[1])
s = json.load(open(sys.argv[2]))
runs = [tuple(map(float, a.split())) for a in sys.argv[3:]]
names = ["sumo alone", "bridge libsumo", "bridge socket", "bridge socket, 9 vars", "libtracicpp+subs",
         "python traci+subs"]
print(f"scenario: {int(steps)} steps of 0.1 s, vehicles seen {s['vehicles_seen']}, "
      f"max concurrent {s['max_concurrent']}")
print(f"{'':24}{'wall s':>8}{'steps/s':>10}{'x sumo':>8}{'CPU s':>8}{'CPU x sumo':>12}")
sw, sc = runs[0]
for name, (w, c) in zip(names, runs):
    print(f"{name:24}{w:8.2f}{steps / w:10.1f}{sw / w:7.2f}x{c:8.2f}{sc / c:11.2f}x")
PY
