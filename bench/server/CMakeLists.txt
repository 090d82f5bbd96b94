# Scoring cost: matching + AP over a split, global vs per-frame sorting.
coopsim_add_benchmark(NAME bench_server SOURCES ap_bench.cpp
  LIBS coopsim_server benchmark::benchmark benchmark::benchmark_main)
# Live scoring per step (cumulative AP growth) and the run store's per-step transaction.
coopsim_add_benchmark(NAME bench_server_live SOURCES live_bench.cpp
  LIBS coopsim_server benchmark::benchmark benchmark::benchmark_main)
