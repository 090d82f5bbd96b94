# Every key the manifest and its lidar o connectivity owners read, with other modes.
name: every_key
sumocfg: scenario.sumocfg
step_length_s: 0.05
duration_steps: 1200
seed: 7
cavs: {mode: nearest, count: 4, anchor: veh3, at_step: 60}
lidar:
  preset: vlp32
  channels: 16
  elevation_top_deg: 10.0
  elevation_bottom_deg: -20.0
  azimuth_steps: 900
  range_max_m: 80
  mount_x_m: 0.5
  mount_y_m: 0.0
  mount_z_m: 1.9
  range_noise_sigmZ_m: 0.02
  drop_probability: 0.05
  intensity_decay_per_m: 0.004
connectivity:
  range_m: 100
  max_partners: 2
  loss: {model: bernoulli, p: 0.1}
  latency_steps: 1
  budget_bytes_per_step: 100000
  budget_policy: lower_ratio
  outages: [{cav: veh3, begin_step: 10, end_step: 20}]
splits: {[0, 800], val: [800, 1000], test: [1000, 1200]}
