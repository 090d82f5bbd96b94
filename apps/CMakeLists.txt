# The `coopsim` binary: argument parsing and wiring only. Each subcommand lives in
# its own cmd_<name>.cpp and registers itself in main.cpp's table.
file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(coopsim ${app_srcs})
target_compile_options(coopsim PRIVATE ${COOPSIM_WARNINGS})
target_compile_definitions(coopsim PRIVATE COOPSIM_VERSION="${PROJECT_VERSION}"
  COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(coopsim PRIVATE coopsim_common CLI11::CLI11 nlohmann_json::nlohmann_json)
foreach(component sim_bridge raycast dataset core_model comm server agent jobs)
  if(TARGET coopsim_${component})
    target_link_libraries(coopsim PRIVATE coopsim_${component})
  endif()
endforeach()
