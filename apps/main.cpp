// coopsim: closed-loop cooperative perception on SUMO traffic (the light binary).
// It runs the commands that need no model itself and hands the others to
// coopsim-torch (torch_forward.hpp). Exit codes: see cli_main.hpp.
#include <cstdio>

#include "bridge_command.hpp"
#include "cli_main.hpp"
#include "commands.hpp"
#include "torch_forward.hpp"

namespace {

void add_light_commands(CLI::App& app) {
  using namespace coopsim::cli;
  add_version_command(app);
  add_world_command(app);
  add_scenario_command(app);
  add_plain_bridge_command(app, std::make_shared<BridgeArgs>());
  add_server_command(app);
  add_pki_command(app);
  add_report_command(app);
  // Listed for --help; never parsed here (main hands them over before parsing).
  for (const TorchCommand& c : kTorchCommands)
    app.add_subcommand(c.name, c.description)->allow_extras()->prefix_command();
}

}  // namespace

int main(int argc, char** argv) {
  if (coopsim::cli::needs_torch_binary(argc, argv)) {
    const std::string why = coopsim::cli::exec_torch_binary(argc, argv);
    std::fprintf(stderr, "coopsim: error: %s\n", why.c_str());
    return 1;
  }
  return coopsim::cli::run_cli(argc, argv, add_light_commands);
}
