coopsim_add_test_suite(NAME agent LIBS coopsim_agent nlohmann_json::nlohmann_json PkgConfig::HTTPLIB
  TIMEOUT 600)
if(TARGET tests_agent)
  add_dependencies(tests_agent coopsim)
endif()
