#pragma once
// Subcommand registration for the coopsim CLI.
//
// Each cmd_<name>.cpp defines one `add_<name>_command(CLI::App&)`: it declares the
// subcommand's options and sets the subcommand's callback, which does the work and
// returns normally (exit 0) or throws coopsim::Error (exit 1, one-line cause) or
// coopsim::UsageError / CLI11 errors (exit 2).
#include <CLI/CLI.hpp>

namespace coopsim::cli {

void add_version_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_world_command(CLI::App& app);
void add_scenario_command(CLI::App& app);
void add_bridge_command(CLI::App& app);
void add_lidar_command(CLI::App& app);
void add_gen_data_command(CLI::App& app);
void add_server_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_agent_command(CLI::App& app);
void add_train_command(CLI::App& app);

}  // namespace coopsim::cli
