#pragma once
// --sumo-transport, --traci, --sumo, --sumo-timeout-s: where a command's SUMO comes from
// (sim_bridge/sumo_connection.hpp), declared alike for every command that steps SUMO.
#include <CLI/CLI.hpp>

#include "coopsim/sim_bridge/sumo_connection.hpp"

namespace coopsim::cli {

void add_sumo_options(CLI::App* sub, sim_bridge::SumoConnection& c);

}  // namespace coopsim::cli
