# CLI tests: the built `coopsim` binary run as a user runs it (train/eval on synthetic
# datasets, gen-data layout and resume, lidar snapshots, CPU levels).
coopsim_add_test_suite(NAME apps LIBS coopsim_test_data coopsim_sim_bridge coopsim_raycast
  coopsim_common nlohmann_json::nlohmann_json
  TIMEOUT 300)
# PCL reads the PCDs of `coopsim lidar` as the reference loader.
target_link_libraries(tests_apps PRIVATE ${PCL_LIBRARIES})
target_include_directories(tests_apps SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
if(TARGET tests_apps AND TARGET coopsim)
  add_dependencies(tests_apps coopsim)
endif()
