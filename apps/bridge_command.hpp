#pragma once
// `coopsim bridge`, split by what it links: the plain bridge (cmd_bridge.cpp, SUMO
// only) is in both binaries; the distributed bridge (--domain, cmd_bridge_domain.cpp:
// lidar casting and scoring through jobs/) only in coopsim-torch, which the light
// `coopsim` hands a `bridge --domain` command to (torch_forward.hpp).
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/sim_bridge/headless_run.hpp"

namespace coopsim::cli {

struct BridgeArgs {
  std::string scenario, out;
  std::optional<int> steps, cavs;
  std::optional<double> cav_rate;
  std::optional<std::uint64_t> seed;
  bool closed_loop = false;
  sim_bridge::SumoConnection sumo;
  sim_bridge::BridgeOnlyConfig plain;    // without --domain
  std::vector<CLI::Option*> plain_only;  // options the distributed mode refuses
};

// Registers `bridge` with its plain options; the callback runs the plain bridge.
// Returns the subcommand so that coopsim-torch can add the --domain mode.
CLI::App* add_plain_bridge_command(CLI::App& app, const std::shared_ptr<BridgeArgs>& args);
// The plain bridge: fills args.plain from the shared options, runs, prints the summary.
void run_plain_bridge(BridgeArgs& args);

}  // namespace coopsim::cli
