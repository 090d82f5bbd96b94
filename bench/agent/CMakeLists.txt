# bench_gen_data: gen-data throughput (frames/s, 5 CAVs, hdl64) on urban_grid with the
# per-stage split (TraCI step, scene update, raycast, masks, writing) in one table.
add_executable(bench_gen_data gen_data_bench.cpp)
target_compile_options(bench_gen_data PRIVATE ${COOPSIM_WARNINGS})
target_compile_definitions(bench_gen_data PRIVATE COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_gen_data PRIVATE coopsim_agent)
