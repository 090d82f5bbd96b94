# Scenario manifest (schema: sim_bridge/include/coopsim/sim_bridge/scenario_manifest.hpp).
# Four-way signalised crossing, 2 lanes per direction, occluding corner buildings and a
# truck-heavy mix (18 % trucks, 5 % buses); sources and regenerate.sh in this folder.
name: intersection
sumocfg: scenario.sumocfg
step_length_s: 0.100
duration_steps: 600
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
splits: {train: [0, 420], val: [420, 510], test: [510, 600]}
