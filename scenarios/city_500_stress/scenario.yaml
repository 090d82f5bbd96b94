# Scenario manifest (schema: sim_bridge/include/coopsim/sim_bridge/scenario_manifest.hpp).
# city_500's net, buildings and traffic with 64 CAVs that are all on the road from step 0,
# three to an edge around the centre, nearest first (make_cavs.py): `coopsim stress`
# takes the first N ids for N CAVs, so every count is one group within talking range.
name: city_500_stress
sumocfg: city_500_stress.sumocfg
step_length_s: 0.100
duration_steps: 300
seed: 42
cavs: {mode: ids, ids: [cav0, cav1, cav2, cav3, cav4, cav5, cav6, cav7, cav8, cav9, cav10, cav11, cav12, cav13, cav14, cav15, cav16, cav17, cav18, cav19, cav20, cav21, cav22, cav23, cav24, cav25, cav26, cav27, cav28, cav29, cav30, cav31, cav32, cav33, cav34, cav35, cav36, cav37, cav38, cav39, cav40, cav41, cav42, cav43, cav44, cav45, cav46, cav47, cav48, cav49, cav50, cav51, cav52, cav53, cav54, cav55, cav56, cav57, cav58, cav59, cav60, cav61, cav62, cav63]}
lidar: {preset: hdl64}
connectivity:
  range_m: 70
  max_partners: 4
  loss: {model: bernoulli, p: 0.0}
  latency_steps: 0
  budget_bytes_per_step: 0
  outages: []
splits: {train: [0, 200], val: [200, 250], test: [250, 300]}
