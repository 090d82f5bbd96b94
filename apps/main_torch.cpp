// coopsim-torch: every coopsim command, linked with libtorch. The light `coopsim`
// executes it for the commands built on jobs/ (torch_forward.hpp); it also runs
// the light commands, so it works on its own. Exit codes: see cli_main.hpp.
#include "cli_main.hpp"
#include "commands.hpp"

namespace {

void add_all_commands(CLI::App& app) {
  using namespace coopsim::cli;
  add_version_command(app);
  add_bench_command(app);
  add_eval_command(app);
  add_world_command(app);
  add_scenario_command(app);
  add_bridge_command(app);
  add_lidar_command(app);
  add_gen_data_command(app);
  add_server_command(app);
  add_pki_command(app);
  add_report_command(app);
  add_run_command(app);
  add_agent_command(app);
  add_train_command(app);
  add_stress_command(app);
}

}  // namespace

int main(int argc, char** argv) {
  return coopsim::cli::run_cli(argc, argv, add_all_commands);
}
