# The soak of `coopsim bench` (issue 19): the default scenario's convoy for an hour of
# simulated time (36,000 steps of scenarios/urban_grid/soak.yaml: the same net, buildings,
# CAVs and traffic density as the main job, driven in a loop), with the run's process
# memory sampled every 5 s. The night fails when the peak RSS after the first 10% of the
# wall time is more than 10% above the highest RSS of that 10% (the working set has
# reached its high-water mark; a leak grows past it). 84 minutes on 2 cores (rtf 0.71:
# 5 agents all the hour, measured at d57894d); run beside the nightly matrix, not in CI:
#   coopsim bench bench/soak.yaml --jobs 1
# Its quality metrics are compared exactly with the previous soak night like any cell's.
name: soak
scenario_root: ../scenarios
timeout_s: 14400          # 4 h: the hour at rtf 0.25 (a loaded machine)
tolerance: 0.15
runs:
  scenarios: [../scenarios/urban_grid/soak.yaml]
  methods: [core]
  cavs: [0]                # the manifest's CAVs: the main job's convoy cav0..cav4
  seeds: [42]
  steps: 36000
  threads: 1
  memory: {sample_s: 5, warmup_frac: 0.10, max_growth: 0.10}
