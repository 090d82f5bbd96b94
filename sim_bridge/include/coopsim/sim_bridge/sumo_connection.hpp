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
//
// timeout_s (socket only, `--sumo-timeout-s`): the longest wait on SUMO, for connecting
// and for each command's reply. A SUMO that does not answer in time (stopped, hung, a
// host gone) ends the run with an error naming the address and the command; a SUMO
// child is then killed. A step of a big city takes well under a second, so the default
// leaves room for a loaded machine. The libsumo transport has no such wait: SUMO runs
// in this thread, and a step stuck inside it cannot be ended safely (no thread can be
// cancelled in the middle of SUMO's code, nor its state trusted afterwards), so a
// timeout given with libsumo is refused rather than silently ignored
// (sim_bridge/README.md, "Stuck SUMO").
#include <optional>
#include <string>
#include <string_view>

namespace coopsim::sim_bridge {

enum class SumoTransport { kLibsumo, kSocket };

// "libsumo" / "socket"; parse_sumo_transport returns nullopt for anything else.
const char* to_string(SumoTransport t);
std::optional<SumoTransport> parse_sumo_transport(std::string_view name);
inline constexpr const char* kSumoTransportChoices = "libsumo, socket";

inline constexpr double kDefaultSumoTimeoutS = 30.0;
inline constexpr double kMaxSumoTimeoutS = 86400.0;

struct SumoConnection {
  SumoTransport transport = SumoTransport::kLibsumo;
  std::string sumo_binary;          // socket: the sumo to launch; empty: default_sumo_binary()
  std::string traci_address;        // socket: "host:port" of a running SUMO to attach to
  std::optional<double> timeout_s;  // socket: longest wait on SUMO, see above; unset: default
};

// Throws coopsim::UsageError naming --sumo-timeout-s unless 0 < timeout_s <= 1 day
// (NaN included): a zero or negative wait would fail every run, an endless one is the
// hang this option exists to end.
void check_sumo_timeout(double timeout_s);

// Throws coopsim::UsageError naming --sumo-timeout-s when a timeout is set but `transport`
// (the one in use, after the socket-only settings chose it) is libsumo: see above.
void check_sumo_timeout_transport(const std::optional<double>& timeout_s, SumoTransport transport);

}  // namespace coopsim::sim_bridge
