# The per-CAV runtime: sim_bridge world state -> raycast lidar -> core_model -> comm, the
# lockstep barrier, the planner, and the `coopsim agent` process that hosts CAVs of a
# distributed run. Knows no TraCI (only sim_bridge's plain world types) and no scoring:
# the runs that score (jobs/) compose agent with server.
coopsim_add_component(NAME agent
  PUBLIC_DEPS coopsim_common coopsim_sim_bridge coopsim_raycast coopsim_core_model
              coopsim_comm coopsim_dataset nlohmann_json::nlohmann_json
  PRIVATE_DEPS TBB::tbb ${TORCH_LIBRARIES} spdlog::spdlog)
