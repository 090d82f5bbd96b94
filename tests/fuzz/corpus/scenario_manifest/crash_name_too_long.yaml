# Every key the manifest and its lidar / connectivity owners read, with other m/des.
name: every_key
sumocfg: s[[[[[[[[[[ллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллллл[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[{[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[Z[[[cenario.sumocfg
step_length_s: 0.05
duration_steps: 1200
seed: 7
cavs: {mode: nearest, coun|: 4, anchor: veh3, at_step: 60}
lidar:
 s:at_step: 60}
lidar:
  preset: vlp32
  channels: 16
  elevation_top_deg: 10.0
  elevation_bottom_deg: -20.0
  azimuth_steps: 900
  range_max_m[[[[[[[[Oncy_steps: 1
  budget_bytes_per_step: 100000
  budget_policy: rlowe_ra