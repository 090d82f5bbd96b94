# The composition layer: a run, a bridge-only run, a data generation, a lidar snapshot
# and the per-method evaluation, each composed from the components below it (agent,
# server, sim_bridge, raycast, core_model, comm, dataset). apps/ only binds options to
# these; nothing below jobs/ depends on it.
coopsim_add_component(NAME jobs
  PUBLIC_DEPS coopsim_common coopsim_sim_bridge coopsim_agent coopsim_server
              nlohmann_json::nlohmann_json
  PRIVATE_DEPS coopsim_raycast coopsim_core_model coopsim_comm
               coopsim_dataset TBB::tbb ${TORCH_LIBRARIES} spdlog::spdlog)
