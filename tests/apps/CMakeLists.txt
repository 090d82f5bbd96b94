# CLI tests of `coopsim train` / `coopsim eval` with model methods: they run the built
# binary on synthetic datasets.
coopsim_add_test_suite(NAME apps LIBS coopsim_dataset coopsim_common nlohmann_json::nlohmann_json TIMEOUT 120)
if(TARGET tests_apps AND TARGET coopsim)
  add_dependencies(tests_apps coopsim)
endif()
