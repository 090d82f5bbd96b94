# ms per agent per frame for each CORE stage.
coopsim_add_benchmark(NAME bench_core_model SOURCES stages_bench.cpp LIBS coopsim_core_model coopsim_agent coopsim_comm coopsim_dataset nlohmann_json::nlohmann_json)
