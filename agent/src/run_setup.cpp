#include "coopsim/agent/run_setup.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "coopsim/comm/connectivity_config.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/yaml_config.hpp"

namespace coopsim::agent {

namespace {

int expected_cavs(const RunConfig& cfg, const sim_bridge::ScenarioManifest& m) {
  if (cfg.cavs) return *cfg.cavs;
  if (m.cavs.mode == sim_bridge::CavMode::kIds) return static_cast<int>(m.cavs.ids.size());
  if (m.cavs.mode == sim_bridge::CavMode::kCount || m.cavs.mode == sim_bridge::CavMode::kNearest)
    return m.cavs.count;
  return 8;
}

}  // namespace

RunSetup make_run_setup(const RunConfig& cfg, int agents_in_process) {
  RunSetup s;
  s.manifest = sim_bridge::load_scenario(cfg.scenario);
  if (agents_in_process < 0) agents_in_process = expected_cavs(cfg, s.manifest);
  s.seed = cfg.seed.value_or(s.manifest.seed);
  YamlReader lidar_yaml(s.manifest.lidar, s.manifest.manifest_path, "lidar");
  s.lidar = raycast::load_lidar_config(lidar_yaml);
  if (!cfg.lidar_preset.empty()) s.lidar = raycast::lidar_preset(cfg.lidar_preset);
  if (cfg.azimuth_steps) s.lidar.azimuth_steps = *cfg.azimuth_steps;
  s.lidar.validate("--lidar/--azimuth-steps: ");
  YamlReader conn_yaml(s.manifest.connectivity, s.manifest.manifest_path, "connectivity");
  comm::ConnectivityConfig conn = comm::load_connectivity(conn_yaml);
  comm::apply_overrides(conn,
                        comm::ConnectivityOverrides{cfg.comm_range_m, cfg.loss_p, cfg.latency_steps,
                                                    cfg.budget_bytes},
                        "command line");
  if (cfg.budget_policy)
    conn.budget_policy =
        *cfg.budget_policy == "drop" ? comm::BudgetPolicy::drop : comm::BudgetPolicy::lower_ratio;
  s.world = sim_bridge::static_world_from_sumocfg(s.manifest.sumocfg_path);

  AgentContext& ctx = s.ctx;
  ctx.model.method = core_model::method_from_name(cfg.method);
  ctx.weights = cfg.weights;
  ctx.connectivity = conn;
  ctx.seed = s.seed;
  ctx.planner = cfg.planner;
  ctx.mask_grid = BevGrid::square(s.seg.extent_m, s.seg.size_px);
  ctx.gather_timeout_ms = cfg.gather_timeout_ms;
  const int parallel = std::max(1, std::min(cfg.threads, agents_in_process));
  ctx.torch_threads = std::max(1, cfg.threads / parallel);
  return s;
}

comm::ParticipantConfig participant_config(const RunConfig& cfg) {
  comm::ParticipantConfig dds;
  dds.domain_id = cfg.domain_id;
  dds.domain_tag = cfg.domain_tag;
  dds.interface_name = cfg.dds_interface;
  dds.peers = cfg.dds_peers;
  if (!dds.peers.empty()) dds.multicast = false;
  // Each process of a host takes a participant index (a port pair) in [0, max - 1], and
  // unicast discovery probes that many ports per peer. Cyclone's default of 10 stopped
  // the 11th process of a distributed run on one host; a run's processes cannot know how
  // many others share the host, so every one allows the most that one domain's ports
  // hold (7410 + 2 * 119 < 7650, the next domain's base): 120 processes per host.
  dds.max_participants = comm::kMaxParticipantsPerHost;
  if (!cfg.dds_security.empty()) {
    if (cfg.hosted_cavs.size() > 1)
      throw UsageError("--dds-security",
                       "a secured agent process holds one CAV identity: run one `coopsim agent "
                       "--cavs ID` per CAV");
    dds.security.dir = cfg.dds_security;
    dds.security.identity = !cfg.hosted_cavs.empty() ? cfg.hosted_cavs.front()
                            : cfg.external_agents    ? "bridge"
                                                     : "run";
  }
  return dds;
}

}  // namespace coopsim::agent

namespace coopsim::agent {

std::string unique_run_tag() {
  char host[64] = {0};
  if (gethostname(host, sizeof host - 1) != 0) std::snprintf(host, sizeof host, "host");
  std::string h;
  for (const char* c = host; *c; ++c)  // the tag goes into Cyclone's XML: keep it plain
    h += std::isalnum(static_cast<unsigned char>(*c)) || *c == '-' ? *c : '_';
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  char tag[160];
  std::snprintf(tag, sizeof tag, "coopsim-run-%s-%ld-%llx", h.c_str(), static_cast<long>(getpid()),
                static_cast<unsigned long long>(ns));
  return tag;
}

}  // namespace coopsim::agent
