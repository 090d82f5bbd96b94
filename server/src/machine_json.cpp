#include "coopsim/server/machine_json.hpp"

#include <cstdio>

namespace coopsim::server {

nlohmann::json machine_json(const MachineInfo& m) {
  return {{"cpu_model", m.cpu_model},
          {"cores", m.cores},
          {"memory_bytes", m.memory_bytes},
          {"hostname", m.hostname},
          {"fingerprint", machine_fingerprint(m)}};
}

nlohmann::json this_machine_json() {
  return machine_json(machine_info());
}

std::string machine_summary(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object() || j.empty()) return "";
  auto str = [&](const char* k) {
    return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : std::string();
  };
  char mem[32] = "? GiB";
  if (j.contains("memory_bytes") && j["memory_bytes"].is_number())
    std::snprintf(mem, sizeof mem, "%.0f GiB", j["memory_bytes"].get<double>() / (1 << 30));
  const std::string cores = j.contains("cores") && j["cores"].is_number_integer()
                                ? std::to_string(j["cores"].get<long long>())
                                : std::string("?");
  return str("cpu_model") + ", " + cores + " cores, " + mem + " (host " + str("hostname") +
         ", fingerprint " + str("fingerprint") + ")";
}

}  // namespace coopsim::server
