# The per-CAV runtime: agents exchanging over real DDS, lockstep, planner, the lidar
# frame and the world -> scene adapter.
coopsim_add_test_suite(NAME agent LIBS coopsim_agent nlohmann_json::nlohmann_json TIMEOUT 600
  PROCESSORS 2)
