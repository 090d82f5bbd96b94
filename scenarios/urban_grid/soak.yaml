# urban_grid for an hour (36,000 steps): the soak of bench/soak.yaml. The same net,
# buildings, vehicle types, connectivity and first-minute traffic as scenario.yaml; the
# CAV convoy drives a closed loop instead of a one-way route, and the background trips
# depart again every 60 s (urban_grid.soak.*.rou.xml), so the load stays what it is in
# the main job's first minute for the whole hour. No splits: nothing trains on it.
# Schema: sim_bridge/include/coopsim/sim_bridge/scenario_manifest.hpp.
name: urban_grid_soak
sumocfg: urban_grid.soak.sumocfg
step_length_s: 0.100
duration_steps: 36000
seed: 42
cavs: {mode: ids, ids: [cav0, cav1, cav2, cav3, cav4]}
lidar: {preset: hdl64}
connectivity:
  range_m: 70
  max_partners: 4
  loss: {model: bernoulli, p: 0.0}
  latency_steps: 0
  budget_bytes_per_step: 0
  outages: []
