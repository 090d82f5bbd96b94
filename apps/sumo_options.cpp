#include "sumo_options.hpp"

#include <string>

#include "coopsim/common/error.hpp"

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
  sub->add_option_function<double>(
         "--sumo-timeout-s",
         [&c](double s) {
           try {
             sim_bridge::check_sumo_timeout(s);
           } catch (const UsageError& e) {
             throw CLI::ValidationError(e.what());  // names the option already
           }
           c.timeout_s = s;
         },
         "socket only: the longest wait on SUMO, connecting and for each reply (default 30); a "
         "SUMO that does not answer in time ends the run with an error and is killed. Refused "
         "with libsumo (exit 2): its step runs in this process and cannot be ended safely")
      ->type_name("S");
}

}  // namespace coopsim::cli
