# PCD codec: coopsim's own against PCL's, same cloud, side by side.
add_executable(bench_dataset pcd_bench.cpp)
target_compile_options(bench_dataset PRIVATE ${COOPSIM_WARNINGS})
target_include_directories(bench_dataset PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(bench_dataset PRIVATE coopsim_dataset ${PCL_LIBRARIES} benchmark::benchmark
                                            benchmark::benchmark_main)
