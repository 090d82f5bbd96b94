coopsim_add_benchmarks(LIBS coopsim_sim_bridge benchmark::benchmark)
# `cmake --build --preset release --target bench_sim_bridge`: steps/s of `coopsim bridge`
# against `sumo` alone and SUMO's Python traci with subscriptions, printed as ratios.
add_custom_target(bench_sim_bridge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bridge_bench.sh $<TARGET_FILE:coopsim>
          ${CMAKE_CURRENT_BINARY_DIR}/scenario
  DEPENDS coopsim
  USES_TERMINAL
  COMMENT "Benchmark: coopsim bridge vs sumo alone vs Python traci")
