coopsim_add_benchmarks(LIBS coopsim_sim_bridge benchmark::benchmark)
# `cmake --build --preset release --target bench_sim_bridge`: whole-process wall time of
# `coopsim bridge` (libsumo and socket transports) against `sumo` alone, SUMO's C++
# libtracicpp and Python traci (all with subscriptions) on scenarios/city_500, printed
# side by side as ratios to `sumo` alone.
coopsim_add_benchmark(NAME bench_libtraci_client SOURCES libtraci_client.cpp LIBS)
target_include_directories(bench_libtraci_client PRIVATE ${Libsumo_INCLUDE_DIR})
find_library(COOPSIM_LIBTRACICPP tracicpp REQUIRED)
target_link_libraries(bench_libtraci_client PRIVATE ${COOPSIM_LIBTRACICPP})
add_custom_target(bench_sim_bridge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bridge_bench.sh $<TARGET_FILE:coopsim>
          $<TARGET_FILE:bench_libtraci_client> ${PROJECT_SOURCE_DIR}/scenarios/city_500/scenario.yaml
  DEPENDS coopsim coopsim-torch bench_libtraci_client
  USES_TERMINAL
  COMMENT "Benchmark: coopsim bridge (libsumo, socket) vs sumo alone vs libtracicpp vs Python traci")

# `cmake --build --preset release --target bench_world_load`: load time of a generated
# 15 km x 15 km city (net + buildings + Embree static scene) against `sumo` loading the
# same files, printed as a ratio. bench_world_load_coopsim is the coopsim side alone.
# The scene adapter (agent/src/world_scene.cpp, the one runs use) is compiled in rather
# than linking coopsim_agent, whose torch dependency is forced onto every binary
# (--no-as-needed) and costs ~1 s of library loading that the `coopsim` CLI does not pay.
coopsim_add_benchmark(NAME bench_world_load_coopsim
  SOURCES world_load.cpp ${PROJECT_SOURCE_DIR}/agent/src/world_scene.cpp
  LIBS coopsim_sim_bridge coopsim_raycast)
target_include_directories(bench_world_load_coopsim PRIVATE ${PROJECT_SOURCE_DIR}/agent/include)
add_custom_target(bench_world_load
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/world_load_bench.sh
          $<TARGET_FILE:bench_world_load_coopsim> ${CMAKE_CURRENT_BINARY_DIR}/world_load
  DEPENDS bench_world_load_coopsim
  USES_TERMINAL
  COMMENT "Benchmark: coopsim world load vs sumo")
