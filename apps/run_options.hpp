#pragma once
// CLI options shared by `coopsim run`, `coopsim agent` and `coopsim bridge --domain`,
// declared once so that the processes of a distributed run read them alike (they must
// be given the same values: each process derives its lidar and connectivity from them).
#include <CLI/CLI.hpp>

#include "coopsim/agent/run_config.hpp"

namespace coopsim::cli {

// --domain, --domain-tag, --dds-interface, --dds-peers. Returns the --domain option
// (the bridge switches to its distributed mode when it is given).
CLI::Option* add_dds_options(CLI::App* sub, agent::RunConfig& c);

// --method, --comm-range, --loss, --latency, --budget, --budget-policy, --lidar,
// --azimuth-steps.
void add_perception_options(CLI::App* sub, agent::RunConfig& c);

}  // namespace coopsim::cli
