coopsim_add_test_suite(NAME server LIBS coopsim_server coopsim_test_data nlohmann_json::nlohmann_json pugixml::pugixml
  SQLite::SQLite3 PkgConfig::HTTPLIB Threads::Threads)
if(TARGET tests_server AND TARGET coopsim)
  # The eval tests run the built `coopsim eval`.
  add_dependencies(tests_server coopsim)
endif()
