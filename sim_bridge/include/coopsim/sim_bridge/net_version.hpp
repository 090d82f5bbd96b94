#pragma once
// Which SUMO wrote a network, checked before any long work. A .net.xml from a newer
// SUMO than this machine's holds what the installed SUMO rejects (vehicle classes such
// as cable_car or subway, new attributes), found only deep in the file or after SUMO
// has started; the head of the file says so up front:
//
//   <!-- generated on ... by Eclipse SUMO netconvert Version 1.20.0     (the writer)
//   <net version="1.20" ...>                    (network format, = the SUMO that began it)
//
// Only major.minor count: a newer minor than installed is an error, the same or an
// older one is fine. The installed version is `sumo --version` at configure time.
//
// Error model: a newer network throws coopsim::Error(path, one line naming both
// versions). What the check cannot read (a missing file, no <net> root) is left to
// the loaders, which report it with the file and line.
#include <optional>
#include <string>

namespace coopsim::sim_bridge {

struct SumoVersion {
  int major = 0, minor = 0, patch = 0;
  bool newer_minor_than(const SumoVersion& o) const {
    return major != o.major ? major > o.major : minor > o.minor;
  }
};

// "1.15.0", "1.20", "v1_20_0+0123-abcdef" -> version; nullopt when the text is none.
std::optional<SumoVersion> parse_sumo_version(const std::string& text);
std::string to_string(const SumoVersion& v);  // "1.15.0"

// The SUMO this build was configured with; nullopt when configure found none (then
// nothing is checked).
std::optional<SumoVersion> installed_sumo_version();

// What the head of a network (plain or gzip; only its first bytes are read) says.
struct NetWriter {
  std::optional<SumoVersion> net_version;  // <net version="...">
  std::optional<SumoVersion> generator;    // "... by Eclipse SUMO <tool> Version X" comment
};
NetWriter read_net_writer(const std::string& net_path);

// Throws when the network was written by a newer SUMO (minor) than `installed`.
void check_net_version(const std::string& net_path, const std::optional<SumoVersion>& installed);
void check_net_version(const std::string& net_path);  // against installed_sumo_version()

// The same for the net-file a .sumocfg names (relative to the .sumocfg). A config that
// cannot be read or names no existing net is left to the loaders.
void check_sumocfg_net_version(const std::string& sumocfg_path);

}  // namespace coopsim::sim_bridge
