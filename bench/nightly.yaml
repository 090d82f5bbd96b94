# The nightly benchmark matrix: `coopsim bench bench/nightly.yaml --jobs 2`
# (README "Nightly benchmarks"). About 10 minutes on the 2-core reference machine.
# Quality cells run once (a run repeats bit for bit for a seed: compared exactly);
# the timing group repeats its cells and each component, and timings are compared
# by the rule in jobs/src/bench_regression.cpp with `tolerance`.
name: nightly
scenario_root: ../scenarios
timeout_s: 600
tolerance: 0.15
repetitions: 3           # of each component
retries: 1               # a failed child process runs once more (stored as `retries`)
runs:
  # quality: methods x changing connectivity, the default scenario's 5 CAVs (0: the
  # manifest's convoy cav0..cav4, as the main job runs; N would be the first N to depart)
  - scenarios: [urban_grid]
    methods: [core, late, none]
    cavs: [0]
    seeds: [42]
    steps: 100
    threads: 1
    connectivity:
      ideal: {}
      lossy: {loss: 0.3, latency_steps: 2}
      budget: {budget_bytes_per_step: 30000, budget_policy: lower_ratio}
      outage: {outages: [{cav: "*", begin_step: 50, end_step: 70}]}
  # a second scenario, fewer CAVs
  - scenarios: [intersection]
    methods: [core]
    cavs: [3]
    seeds: [7]
    steps: 80
    threads: 1
    connectivity:
      ideal: {}
      short_range: {range_m: 40}
  # timing: the main job's shape, repeated
  - scenarios: [urban_grid]
    methods: [core]
    cavs: [0]
    seeds: [42]
    steps: 60
    repetitions: 3
    threads: 1
    timing_checks: [cpu_ms_per_step]
components:
  core_model: {frames: 5, partners: 2}   # model ms (CPU) per agent per frame
  raycast: {}                            # full lidar pipeline / bare Embree packets
  comm_latency: {seconds: 2}             # feature message latency / ddsperf's
  bridge: {scenario: city_500, steps: 600}   # coopsim bridge / sumo alone (CPU)
