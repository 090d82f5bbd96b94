# The composition layer: a run, a bridge-only run, a data generation, a lidar snapshot
# and the per-method evaluation, each composed from the components below it (agent,
# server, sim_bridge, raycast, core_model, comm, dataset). apps/ only binds options to
# these; nothing below jobs/ depends on it.
coopsim_add_component(NAME jobs
  PUBLIC_DEPS coopsim_common coopsim_sim_bridge coopsim_agent coopsim_server
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS coopsim_raycast coopsim_core_model coopsim_comm
               coopsim_dataset TBB::tbb ${TORCH_LIBRARIES} spdlog::spdlog)
# `coopsim bench` writes its two tables into the run store file itself, and runs the
# bridge benchmark script of the source tree.
if(TARGET coopsim_jobs)
  target_link_libraries(coopsim_jobs PRIVATE SQLite::SQLite3)
  set_property(SOURCE src/bench_component.cpp APPEND PROPERTY COMPILE_DEFINITIONS
    COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
