# PCD codec: coopsim's own against PCL's, same cloud, side by side.
coopsim_add_benchmark(NAME bench_dataset SOURCES pcd_bench.cpp
  LIBS coopsim_dataset ${PCL_LIBRARIES} benchmark::benchmark benchmark::benchmark_main)
target_include_directories(bench_dataset PRIVATE ${PCL_INCLUDE_DIRS})
