#!/usr/bin/env bash
# The datasets of the evaluation and training protocol (weights/README.md):
#   train/<scenario>     SUMO seed 42 (the manifests'), every 5th step of all splits
#   val/<scenario>       seed 7, every 20th step: early stopping / model selection
#   test_s<seed>/<scen>  seeds 101, 102, 103, every 20th step: the held-out numbers
#   test_s<seed>/osm_town  the same seeds on a scenario never trained on
#   latency/urban_grid   seed 101, every step of the first 200: partners' frames at
#                        t - K for the latency sweep (eval --latency-steps K)
# Every CAV is a quarter of all vehicles (--cav-rate 0.25). gen-data resumes, so a
# second run only fills in what is missing. Usage: scripts/make_protocol_data.sh DIR [COOPSIM]
set -euo pipefail
out=${1:?usage: make_protocol_data.sh DIR [COOPSIM]}
coopsim=${2:-build/release/bin/coopsim}
trained=(urban_grid intersection highway_merge town)
gen() {  # scenario dir seed split every [extra...]
  local s=$1 dir=$2 seed=$3 split=$4 every=$5
  shift 5
  "$coopsim" gen-data "scenarios/$s/scenario.yaml" --out "$dir" --seed "$seed" --split "$split" \
    --every "$every" --cav-rate 0.25 "$@"
}
for s in "${trained[@]}"; do gen "$s" "$out/train/$s" 42 train 5; done
for s in "${trained[@]}"; do gen "$s" "$out/val/$s" 7 val 20; done
for seed in 101 102 103; do
  for s in "${trained[@]}" osm_town; do gen "$s" "$out/test_s$seed/$s" "$seed" test 20; done
done
gen urban_grid "$out/latency/urban_grid" 101 test 1 --frames 200
