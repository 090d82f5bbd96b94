#!/bin/bash
# World load time of coopsim against `sumo` on the same city-sized input: a netgenerate
# grid (default 60 x 60 nodes, 250 m blocks, 3 lanes each way: 15 km x 15 km, ~120,000
# lanes with the internal ones, 45 MB) plus ~14,000 buildings written from its blocks by
# world_load_polys.py. Both are generated into the build dir on the first run.
#
#   sumo:    `sumo -c world.sumocfg --end 0` (net + the polygon file), whole process;
#   coopsim: bench_world_load_coopsim (net + polygons -> static world -> Embree static
#            scene), whole process.
# Each is run REPEAT times (default 3) and the fastest wall time kept: the build machine
# is shared, and the fastest run is the one least disturbed by others.
#   usage: world_load_bench.sh <bench_world_load_coopsim> <dir> [grid nodes per side]
set -euo pipefail
LOADER=$(realpath "$1")
DIR=$2
N=${3:-60}
LENGTH=250
REPEAT=${REPEAT:-3}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
HERE=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$DIR"
cd "$DIR"
NET=grid$N.net.xml
if [ ! -f "grid$N.sumocfg" ]; then
  netgenerate --grid --grid.number "$N" --grid.length $LENGTH --default.lanenumber 3 \
    --default.speed 13.89 --no-turnarounds true --seed 42 -o "$NET" >/dev/null 2>&1
  python3 "$HERE/world_load_polys.py" "$N" $LENGTH "grid$N.poly.xml"
  cat >"grid$N.sumocfg" <<CFG
<configuration>
  <input><net-file value="$NET"/><additional-files value="grid$N.poly.xml"/></input>
</configuration>
CFG
fi

# Fastest wall time (s) of REPEAT runs; that run's output is kept in the log named first.
fastest() {
  local log=$1 best="" t
  shift
  for _ in $(seq "$REPEAT"); do
    if ! /usr/bin/time -f "%e" -o timing.txt "$@" >run.log 2>&1; then
      echo "failed: $* (output in $PWD/run.log):" >&2
      tail -5 run.log >&2
      exit 1
    fi
    t=$(tail -1 timing.txt)
    if [ -z "$best" ] || python3 -c "import sys; sys.exit(not float('$t') < float('$best'))"; then
      best=$t
      cp run.log "$log"
    fi
  done
  echo "$best"
}

sumo_s=$(fastest sumo.log sumo -c "grid$N.sumocfg" --end 0 --no-step-log true -v \
  --duration-log.disable true --xml-validation never)
coopsim_s=$(fastest coopsim.log "$LOADER" "grid$N.sumocfg")

lanes=$(grep -c "<lane " "$NET" || true)
mb=$(du -m "$NET" | cut -f1)
echo "input: $NET ($mb MB, $lanes lanes incl. internal) + grid$N.poly.xml"
grep -E "^Loading (net-file|additional-files)" sumo.log | sed 's/^/sumo: /' || true
grep "^coopsim:" coopsim.log || cat coopsim.log
python3 - "$sumo_s" "$coopsim_s" <<'PY'
import sys
s, c = float(sys.argv[1]), float(sys.argv[2])
print(f"wall (fastest of runs): sumo {s:.2f} s, coopsim {c:.2f} s, coopsim/sumo = {c / s:.2f}x")
PY
