// StressConfig::check and the --cavs list parser (jobs/stress.hpp).
#include <cerrno>
#include <cstdlib>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/jobs/stress.hpp"

namespace coopsim::jobs {

namespace {
constexpr int kMaxCavs = 120;  // a Cyclone participant index per process, 120 at most
}

std::vector<int> parse_cav_counts(const std::string& list) {
  if (list.empty()) throw UsageError("--cavs", "empty list (give counts like 1,2,4,8)");
  std::vector<int> out;
  size_t pos = 0;
  while (pos <= list.size()) {
    const size_t comma = list.find(',', pos);
    const std::string item =
        list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    if (item.empty() || item.find_first_not_of("0123456789") != std::string::npos)
      throw UsageError("--cavs", "'" + item + "' in '" + list + "' is not a CAV count");
    errno = 0;
    const long v = std::strtol(item.c_str(), nullptr, 10);
    if (errno != 0 || v < 1 || v > kMaxCavs)
      throw UsageError("--cavs", "count " + item + " outside 1.." + std::to_string(kMaxCavs));
    if (!out.empty() && v <= out.back())
      throw UsageError("--cavs", "counts must be strictly ascending ('" + list + "')");
    out.push_back(static_cast<int>(v));
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return out;
}

void StressConfig::check() const {
  if (scenario.empty()) throw UsageError("scenario", "name a scenario manifest");
  if (cavs.empty()) throw UsageError("--cavs", "no CAV counts");
  for (size_t i = 0; i < cavs.size(); ++i) {
    if (cavs[i] < 1 || cavs[i] > kMaxCavs)
      throw UsageError(
          "--cavs", "count " + std::to_string(cavs[i]) + " outside 1.." + std::to_string(kMaxCavs));
    if (i > 0 && cavs[i] <= cavs[i - 1])
      throw UsageError("--cavs", "counts must be strictly ascending");
  }
  if (steps < 2 || steps > 100000) throw UsageError("--steps", "must be in 2..100000");
  if (warmup_steps < 0 || warmup_steps >= steps)
    throw UsageError("--warmup-steps", "must be in 0..steps-1 (" + std::to_string(steps) + ")");
  if (agent_processes < 1 || agent_processes > kMaxCavs)
    throw UsageError("--agent-processes", "must be in 1.." + std::to_string(kMaxCavs));
  if (hosts < 1 || hosts > 16) throw UsageError("--hosts", "must be in 1..16");
  if (hosts > 1 && agent_processes < hosts)
    throw UsageError("--hosts", "needs at least one agent process per host (--agent-processes " +
                                    std::to_string(agent_processes) + " < --hosts " +
                                    std::to_string(hosts) + ")");
  if (threads < 1 || threads > 256) throw UsageError("--threads", "must be in 1..256");
  if (domain_id > 232) throw UsageError("--domain", "must be in 0..232");
  if (run_timeout_s < 1) throw UsageError("--run-timeout-s", "must be >= 1");
  if (ready_timeout_ms < 1) throw UsageError("--ready-timeout-ms", "must be >= 1");
  if (azimuth_steps && (*azimuth_steps < 8 || *azimuth_steps > 100000))
    throw UsageError("--azimuth-steps", "must be in 8..100000");
  if (!dds_peers.empty() && hosts > 1)
    throw UsageError("--dds-peers", "not with --hosts (the hosts' addresses are the peers)");
  if (out_dir.empty()) throw UsageError("--out", "must not be empty");
}

}  // namespace coopsim::jobs
