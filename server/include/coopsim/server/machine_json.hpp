#pragma once
// The machine a run ran on as JSON, the one shape stored with a run (runs.machine_json),
// served by the HTTP API and written into `coopsim run`'s summary.json:
//   {"cpu_model", "cores", "memory_bytes", "hostname", "fingerprint"}
// (fingerprint: coopsim::machine_fingerprint, the key timings are compared under).
#include <nlohmann/json.hpp>

#include "coopsim/common/build_info.hpp"

namespace coopsim::server {

nlohmann::json machine_json(const MachineInfo& m);
nlohmann::json this_machine_json();  // machine_json(machine_info())

// "AMD EPYC, 2 cores, 8 GiB (host vm, fingerprint 1a2b...)" for tables and pages; ""
// for an empty or unparsable document (runs stored before machines were recorded).
std::string machine_summary(const std::string& machine_json_text);

}  // namespace coopsim::server
