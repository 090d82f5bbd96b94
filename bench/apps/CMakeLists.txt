# `cmake --build --preset release --target bench_startup`: start-up of the light
# `coopsim` against `coopsim-torch` (apps/torch_forward.hpp), side by side.
add_custom_target(bench_startup
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/startup_bench.sh ${PROJECT_BINARY_DIR}/bin
  DEPENDS coopsim coopsim-torch
  USES_TERMINAL
  COMMENT "Benchmark: coopsim start-up, light vs torch")
