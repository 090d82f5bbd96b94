#include "sumo_options.hpp"

#include <string>

namespace coopsim::cli {

void add_sumo_options(CLI::App* sub, sim_bridge::SumoConnection& c) {
  sub->add_option_function<std::string>(
         "--sumo-transport",
         [&c](const std::string& name) {
           const auto t = sim_bridge::parse_sumo_transport(name);
           if (!t) {
             throw CLI::ValidationError("--sumo-transport",
                                        "expected one of " +
                                            std::string(sim_bridge::kSumoTransportChoices) +
                                            ", got '" + name + "'");
           }
           c.transport = *t;
         },
         "libsumo: SUMO in this process (default, fastest, one per process); socket: a sumo "
         "child over TraCI (a SUMO crash cannot take the run down)")
      ->type_name("NAME");
  sub->add_option("--traci", c.traci_address,
                  "attach to a running SUMO at HOST:PORT (sumo-gui, co-simulation; socket)");
  sub->add_option("--sumo", c.sumo_binary,
                  "sumo binary to launch (socket transport; default: $COOPSIM_SUMO or sumo)");
}

}  // namespace coopsim::cli
