# Scenario manifest (schema: sim_bridge/include/coopsim/sim_bridge/scenario_manifest.hpp).
# Imported by coopsim scenario import-osm from town.osm: 60 edges, 51 buildings, seed 42.
name: osm_town
sumocfg: scenario.sumocfg
step_length_s: 0.100
duration_steps: 600
seed: 42
cavs: {mode: rate, rate: 0.3, seed: 42}
lidar: {preset: hdl64}
connectivity:
  range_m: 70
  max_partners: 4
  loss: {model: bernoulli, p: 0.0}
  latency_steps: 0
  budget_bytes_per_step: 0
  outages: []
splits: {train: [0, 420], val: [420, 510], test: [510, 600]}
