# SUMO side: TraCI client, SUMO process, scenario manifests, static world, world state.
# Must not know torch, Embree or DDS.
coopsim_add_component(NAME sim_bridge
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS pugixml::pugixml ZLIB::ZLIB nlohmann_json::nlohmann_json)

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
