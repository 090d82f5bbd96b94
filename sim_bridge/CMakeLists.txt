# SUMO side: TraCI client, SUMO process, scenario manifests, static world, world state.
# Must not know torch, Embree or DDS.
coopsim_add_component(NAME sim_bridge
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS pugixml::pugixml ZLIB::ZLIB nlohmann_json::nlohmann_json spdlog::spdlog)

# The libsumo transport (SUMO in this process) is a module loaded with dlopen when a
# headless run starts (src/libsumo_loader.cpp): libsumocpp needs ~200 shared libraries
# (~0.4 s to load) that commands which never step SUMO must not pay.
add_library(coopsim_libsumo MODULE libsumo/libsumo_link.cpp)
target_include_directories(coopsim_libsumo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(coopsim_libsumo PRIVATE ${COOPSIM_WARNINGS})
target_link_libraries(coopsim_libsumo PRIVATE Libsumo::libsumocpp)
set_target_properties(coopsim_libsumo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
                      CXX_VISIBILITY_PRESET hidden)
add_dependencies(coopsim_sim_bridge coopsim_libsumo)
target_compile_definitions(coopsim_sim_bridge PRIVATE
  COOPSIM_LIBSUMO_MODULE_PATH="$<TARGET_FILE:coopsim_libsumo>")
target_link_libraries(coopsim_sim_bridge PRIVATE ${CMAKE_DL_LIBS})

# The SUMO a network may be written by at most (net_version.hpp): this machine's, from
# `sumo --version` at configure time (reconfigure after upgrading SUMO).
find_program(COOPSIM_SUMO_EXECUTABLE sumo)
set(COOPSIM_SUMO_VERSION "")
if(COOPSIM_SUMO_EXECUTABLE)
  execute_process(COMMAND ${COOPSIM_SUMO_EXECUTABLE} --version OUTPUT_VARIABLE sumo_version_out
                  ERROR_QUIET TIMEOUT 30)
  if(sumo_version_out MATCHES "Version v?([0-9]+)[._]([0-9]+)[._]([0-9]+)")
    set(COOPSIM_SUMO_VERSION "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}")
  endif()
endif()
if(COOPSIM_SUMO_VERSION)
  message(STATUS "coopsim: SUMO ${COOPSIM_SUMO_VERSION} (networks from newer SUMOs are refused)")
else()
  message(WARNING "coopsim: no `sumo --version`: networks from newer SUMOs are not detected")
endif()
set_source_files_properties(src/net_version.cpp PROPERTIES
  COMPILE_DEFINITIONS COOPSIM_SUMO_VERSION="${COOPSIM_SUMO_VERSION}")
