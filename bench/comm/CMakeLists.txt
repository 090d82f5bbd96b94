# One-way latency of a feature message through the comm wrapper vs ddsperf.
add_executable(bench_comm_latency latency_bench.cpp)
target_compile_options(bench_comm_latency PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(bench_comm_latency PRIVATE coopsim_comm)
