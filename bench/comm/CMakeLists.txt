# One-way latency of a feature message through the comm wrapper vs ddsperf.
coopsim_add_benchmark(NAME bench_comm_latency SOURCES latency_bench.cpp LIBS coopsim_comm)
