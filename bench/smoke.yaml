# The smoke matrix of `coopsim bench` (tests/jobs/bench_smoke_test.cpp; under a minute on
# 2 cores): every part of a night once, small. bench/nightly.yaml is the real one.
name: smoke
scenario_root: ../scenarios
timeout_s: 180
tolerance: 0.50     # tiny cells on a shared machine: timings only flag a 50% slip
repetitions: 2      # of each component
retries: 1          # a benchmark program that trips on a loaded machine runs again
runs:
  scenarios: [urban_grid]
  methods: [core, late]
  cavs: [3]
  seeds: [42]
  steps: 25
  threads: 1
  connectivity:
    ideal: {}
    lossy: {loss: 0.3, latency_steps: 1}
components:
  core_model: {frames: 2, partners: 2}
  comm_latency: {seconds: 1}   # ddsperf counts whole seconds
