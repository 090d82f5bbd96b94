#!/usr/bin/env bash
# The CORE paper's robustness study on coopsim's held-out data: AP@0.7 of every method
# with Gaussian noise on the partners' poses (sigma 0, 0.2, ..., 1.0 m on x and y and
# the same number of degrees on the heading) and with 0-3 steps (0-300 ms) of latency
# on the partners' clouds and poses. Every eval appends one row to OUT/robustness.json
# (key <method>_noise<S> or <method>_latency<K>, with its bootstrap interval); then
# OUT/robustness_noise.png and OUT/robustness_latency.png plot AP@0.7 per method.
#
#   scripts/robustness_sweep.sh --data DIR [--data DIR2 ...] [--latency-data DIR ...]
#       [--split test] [--weights weights] [--methods "none late early fcooper core ..."]
#       [--noise "0 0.2 0.4 0.6 0.8 1.0"] [--latency "0 1 2 3"] [--out runs/robustness]
#       [--coopsim build/release/bin/coopsim] [-- extra coopsim eval options...]
#
# Latency needs datasets sampled every step (`gen-data --every 1`): --latency-data
# names them (default: the --data roots). Every latency row skips the ego-frames within
# the largest K of the recording's start (--skip-first-steps), so all K score the same
# frames; compare latency rows with each other, not with noise rows of other data. `late`
# runs the `none` weights (its network). A failed eval is reported and the sweep goes on.
set -euo pipefail

cd "$(dirname "$0")/.."
data=()
latency_data=()
split=test
weights=weights
methods="none late early fcooper core core_norecon attfuse v2vnet disconet where2comm"
noise="0 0.2 0.4 0.6 0.8 1.0"
latency="0 1 2 3"
out=runs/robustness
coopsim=build/release/bin/coopsim
extra=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --data) data+=(--data "$2"); shift 2 ;;
    --latency-data) latency_data+=(--data "$2"); shift 2 ;;
    --split) split="$2"; shift 2 ;;
    --weights) weights="$2"; shift 2 ;;
    --methods) methods="$2"; shift 2 ;;
    --noise) noise="$2"; shift 2 ;;
    --latency) latency="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --coopsim) coopsim="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "robustness_sweep.sh: unknown option '$1' (see the header of $0)" >&2; exit 2 ;;
  esac
done
[[ ${#data[@]} -gt 0 ]] || { echo "robustness_sweep.sh: give --data DIR" >&2; exit 2; }
[[ ${#latency_data[@]} -gt 0 ]] || latency_data=("${data[@]}")
[[ -x "$coopsim" ]] || { echo "robustness_sweep.sh: $coopsim is not built" >&2; exit 1; }
max_latency=0
for k in $latency; do [[ $k -gt $max_latency ]] && max_latency=$k; done
mkdir -p "$out"
rows="$out/robustness.json"
failed=0

# one_eval KEY METHOD DATA-ARGS... -- EVAL-ARGS...
one_eval() {
  local key="$1" m="$2"; shift 2
  local w="$weights/$m.pt"
  [[ "$m" == late ]] && w="$weights/none.pt"
  echo "[$key] coopsim eval --method $m $*"
  if ! "$coopsim" eval --method "$m" --weights "$w" --split "$split" --egos all \
      --png-frames 0 --out "$out/$key" --append-to "$rows" --append-key "$key" \
      "$@" "${extra[@]}" > "$out/$key.log" 2>&1; then
    echo "robustness_sweep.sh: $key failed (see $out/$key.log)" >&2
    failed=$((failed + 1))
  else
    grep -m1 " on .* frames:" "$out/$key.log" || true
  fi
}

for m in $methods; do
  for s in $noise; do
    one_eval "${m}_noise${s}" "$m" "${data[@]}" --pose-noise-m "$s" --pose-noise-deg "$s"
  done
  for k in $latency; do
    one_eval "${m}_latency${k}" "$m" "${latency_data[@]}" --latency-steps "$k" \
        --skip-first-steps "$max_latency"
  done
done

"$coopsim" eval --plot-robustness "$rows" --out "$out"
echo "rows in $rows; $failed eval(s) failed"
[[ $failed -eq 0 ]]
