#pragma once
// Where a run's SUMO comes from: the one setting every command that steps SUMO takes
// (`--sumo-transport`, `--traci`, `--sumo`), and the bridge's rule for it.
//
//   libsumo (default): SUMO inside this process. Fastest; ONE simulation per process,
//     and a crash of SUMO itself ends the process.
//   socket: our TraCI client, to a `sumo` child (its own process: a SUMO crash is
//     reported, the run's files kept) or, with traci_address, to a SUMO someone else
//     runs (sumo-gui, multi-client co-simulation, another machine).
// Naming a sumo binary or an address selects the socket transport.
#include <optional>
#include <string>
#include <string_view>

namespace coopsim::sim_bridge {

enum class SumoTransport { kLibsumo, kSocket };

// "libsumo" / "socket"; parse_sumo_transport returns nullopt for anything else.
const char* to_string(SumoTransport t);
std::optional<SumoTransport> parse_sumo_transport(std::string_view name);
inline constexpr const char* kSumoTransportChoices = "libsumo, socket";

struct SumoConnection {
  SumoTransport transport = SumoTransport::kLibsumo;
  std::string sumo_binary;    // socket: the sumo to launch; empty: default_sumo_binary()
  std::string traci_address;  // socket: "host:port" of a running SUMO to attach to
};

}  // namespace coopsim::sim_bridge
