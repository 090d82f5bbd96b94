# Two binaries (torch_forward.hpp): `coopsim`, the commands that need no model and
# no libtorch (it starts in milliseconds, and `coopsim server` maps no torch), and
# `coopsim-torch`, every command; `coopsim` execs it for run, agent, eval, train,
# gen-data, lidar and bridge --domain. Each subcommand lives in its own cmd_<name>.cpp.
set(light_commands cmd_version.cpp cmd_world.cpp cmd_scenario.cpp cmd_bridge.cpp
    cmd_server.cpp cmd_report.cpp cmd_pki.cpp stop_signals.cpp sumo_options.cpp cli_main.cpp)

# Compiled once for both binaries (an object library), not once per binary: most of
# these files cost 7-15 s to compile, ~6 s of it CLI11's header (header-only in Debian;
# a precompiled header of it was measured slower still: loading its 130 MB .gch took
# 5.5 s per file).
add_library(coopsim_cli_light OBJECT ${light_commands})
add_executable(coopsim main.cpp torch_forward.cpp)
add_executable(coopsim-torch main_torch.cpp cmd_bridge_domain.cpp
  cmd_eval.cpp cmd_lidar.cpp cmd_gen_data.cpp cmd_run.cpp cmd_agent.cpp cmd_train.cpp
  eval_append.cpp model_options.cpp run_options.cpp cmd_stress.cpp)

# `coopsim bench` (jobs/bench.hpp): the nightly benchmark matrix.
target_sources(coopsim-torch PRIVATE cmd_bench.cpp)

foreach(app coopsim_cli_light coopsim coopsim-torch)
  target_compile_options(${app} PRIVATE ${COOPSIM_WARNINGS})
  target_compile_definitions(${app} PRIVATE COOPSIM_VERSION="${PROJECT_VERSION}"
    COOPSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(${app} PRIVATE coopsim_common coopsim_sim_bridge coopsim_server
    CLI11::CLI11 nlohmann_json::nlohmann_json)
endforeach()
target_link_libraries(coopsim PRIVATE coopsim_cli_light)
target_link_libraries(coopsim-torch PRIVATE coopsim_cli_light coopsim_raycast coopsim_dataset coopsim_core_model
  coopsim_comm coopsim_agent coopsim_jobs)
# `coopsim` hands commands to coopsim-torch: build both whenever one is asked for.
add_dependencies(coopsim coopsim-torch)
