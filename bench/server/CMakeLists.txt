# Scoring cost: matching + AP over a split, global vs per-frame sorting.
add_executable(bench_server ap_bench.cpp)
target_compile_options(bench_server PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(bench_server PRIVATE coopsim_server benchmark::benchmark benchmark::benchmark_main)

# Live scoring per step (cumulative AP growth) and the run store's per-step transaction.
add_executable(bench_server_live live_bench.cpp)
target_compile_options(bench_server_live PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(bench_server_live PRIVATE coopsim_server benchmark::benchmark benchmark::benchmark_main)
