# The per-CAV runtime: wires sim_bridge world state -> raycast lidar -> core_model ->
# comm. Knows no TraCI (only sim_bridge's plain world types). The embedded run
# (run_*) also scores with server/ (which knows no torch or Embree).
coopsim_add_component(NAME agent
  PUBLIC_DEPS coopsim_common coopsim_sim_bridge coopsim_raycast coopsim_core_model
              coopsim_comm coopsim_dataset coopsim_server nlohmann_json::nlohmann_json
  PRIVATE_DEPS TBB::tbb ${TORCH_LIBRARIES} spdlog::spdlog)
