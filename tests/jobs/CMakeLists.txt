# The composed jobs: embedded, distributed (spawned `coopsim agent` processes, network
# namespaces) and live-scored runs, run isolation, BEV pictures.
coopsim_add_test_suite(NAME jobs LIBS coopsim_jobs coopsim_agent coopsim_comm CycloneDDS::ddsc
  nlohmann_json::nlohmann_json
  PkgConfig::HTTPLIB TIMEOUT 600 PROCESSORS 2)
if(TARGET tests_jobs)
  add_dependencies(tests_jobs coopsim)
endif()
