#pragma once
// Subcommand registration for the coopsim CLI.
//
// Each cmd_<name>.cpp defines one `add_<name>_command(CLI::App&)`: it declares the
// subcommand's options and sets the subcommand's callback, which does the work and
// returns normally (exit 0) or throws coopsim::Error (exit 1, one-line cause) or
// coopsim::UsageError / CLI11 errors (exit 2).
#include <CLI/CLI.hpp>

#include <string_view>

namespace coopsim::cli {

// The commands only coopsim-torch has (apps/torch_forward.hpp), with the one-line
// description each registers and the light `coopsim` lists in --help.
struct TorchCommand {
  const char* name;
  const char* description;
};
inline constexpr TorchCommand kTorchCommands[] = {
    {"bench", "Nightly benchmark matrix: cells, store, regression check, report, JUnit"},
    {"run", "Closed-loop cooperative perception run (embedded)"},
    {"agent", "CAV agents of a distributed run (one DDS domain)"},
    {"eval", "Score a method offline on a dataset split (AP, IoU, bytes)"},
    {"train", "Train a fusion method on a dataset (OPV2V layout)"},
    {"gen-data", "Generate an OPV2V-layout dataset (lidar, labels, ground truth, BEV masks)"},
    {"lidar", "Raycast the CAVs (or one vehicle) at one step"},
    {"stress", "Agent-count stress sweep: cost per agent-step, real time, DDS, memory"},
};
inline const char* torch_command_description(std::string_view name) {
  for (const TorchCommand& c : kTorchCommands)
    if (name == c.name) return c.description;
  return "";
}

void add_version_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_world_command(CLI::App& app);
void add_scenario_command(CLI::App& app);
void add_bridge_command(CLI::App& app);
void add_lidar_command(CLI::App& app);
void add_gen_data_command(CLI::App& app);
void add_server_command(CLI::App& app);
void add_pki_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_agent_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_stress_command(CLI::App& app);

}  // namespace coopsim::cli
