# One benchmark program per *_bench.cpp in this folder: bench_<name>.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(bench_${name} ${src})
  target_compile_options(bench_${name} PRIVATE ${COOPSIM_WARNINGS})
  target_compile_definitions(bench_${name} PRIVATE COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_${name} PRIVATE coopsim_agent nlohmann_json::nlohmann_json)
endforeach()
