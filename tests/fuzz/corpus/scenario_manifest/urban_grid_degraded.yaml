# urban_grid under poor connectivity: the same traffic as scenario.yaml, with bursty
# Gilbert-Elliott loss, 2 steps of latency, a per-link byte budget and two outages
# (one CAV's radio for 10 s, and the central junction's area for 10 s).
# Schema: sim_bridge/include/coopsim/sim_bridge/scenario_manifest.hpp.
name: urban_grid_degraded
sumocfg: scenario.sumocfg
step_length_s: 0.100
duration_steps: 600
seed: 42
cavs: {mode: ids, ids: [cav0, cav1, cav2, cav3, cav4]}
lidar: {preset: hdl64}
connectivity:
  range_m: 70
  max_partners: 4
  loss: {model: gilbert_elliott, p_good_to_bad: 0.05, p_bad_to_good: 0.3, loss_good: 0.01, loss_bad: 0.6}
  latency_steps: 2
  budget_bytes_per_step: 200000
  outages:
    - {cav: cav2, begin_step: 200, end_step: 300}
    - {area: [180, 180, 220, 220], begin_step: 350, end_step: 450}
splits: {train: [0, 420], val: [420, 510], test: [510, 600]}
