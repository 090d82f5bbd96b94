# One-way latency of a feature message through the comm wrapper vs ddsperf.
coopsim_add_benchmark(NAME bench_comm_latency SOURCES latency_bench.cpp LIBS coopsim_comm)
# Cyclone's shared memory (iceoryx) against UDP loopback for 450 KB samples of a
# fixed-size type between two processes (needs iox-roudi: the `iceoryx` package).
idlc_generate(TARGET coopsim_bench_shm_idl FILES ${CMAKE_CURRENT_SOURCE_DIR}/shm_blob.idl)
coopsim_add_benchmark(NAME bench_comm_shm SOURCES shm_bench.cpp LIBS coopsim_bench_shm_idl
  CycloneDDS::ddsc)
