#pragma once
// The one typed config of a `coopsim run`: every knob with its default here; the CLI
// (apps/cmd_run.cpp) only fills it. check() rejects out-of-range values naming the
// option (never clamps).
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/agent/planner.hpp"
#include "coopsim/sim_bridge/sumo_connection.hpp"

namespace coopsim::agent {

struct RunConfig {
  std::string scenario;             // manifest (.yaml) or .sumocfg
  std::string method = "core";      // core | core_norecon | fcooper | early | late | none
  std::optional<int> cavs;          // overrides the manifest's CAV selection ("first N")
  std::optional<double> cav_rate;   // overrides it with a penetration rate in (0, 1]
  sim_bridge::SumoConnection sumo;  // libsumo by default
  std::optional<int> steps;         // default: the manifest's duration_steps
  std::optional<double> comm_range_m, loss_p;
  std::optional<std::uint32_t> latency_steps;
  std::optional<std::uint64_t> budget_bytes;
  std::optional<std::string> budget_policy;  // drop | lower_ratio
  std::optional<std::uint64_t> seed;         // SUMO, lidar noise, loss draws
  std::string out_dir = "run_out";
  std::string weights;     // CORE checkpoint; empty: the model's seeded random init
  int threads = 2;         // TBB workers over agents; torch threads fill the rest
  bool open_loop = false;  // keep SUMO's control of the CAVs (comparison)
  std::uint32_t domain_id = 0;
  std::string domain_tag;  // DDS discovery tag (keeps parallel runs/tests apart)
  // DDS networking (comm/README.md): the interface DDS uses ("lo" on one host; "" lets
  // Cyclone pick) and unicast discovery peers. Peers turn multicast off: they are for
  // networks where multicast does not reach (or is not wanted), e.g. between hosts.
  std::string dds_interface = "lo";
  std::vector<std::string> dds_peers;
  // DDS Security (comm/dds_security.hpp): a `coopsim pki init` folder. The identity
  // follows the role: `run` for an embedded run, `bridge` for a distributed bridge, the
  // hosted CAV's id for `coopsim agent`. Empty: plain DDS, as before.
  std::string dds_security;
  std::string lidar_preset;          // overrides the manifest's lidar preset
  std::optional<int> azimuth_steps;  // overrides the lidar's rays per beam (tests)
  int gather_timeout_ms = 1000;      // how long an agent waits for partners' messages
  int ready_timeout_ms = 2000;       // lockstep barrier: a slower agent is reported
  int png_frames = 3;                // BEV pictures written (steps spread over the run)
  bool progress = true;
  // Live scoring in this process (the server core): a SQLite run store (`--db`) fed
  // every step, and the HTTP API + dashboard over it (`--http HOST:PORT`, needs --db).
  // Empty: off (the run writes only its folder, as before).
  std::string live_db, live_http;
  // Distributed mode: this process is only the bridge and the scorer; the CAV agents
  // run in `coopsim agent` processes on the same DDS domain (lockstep over coopsim_ready).
  bool external_agents = false;
  int agent_processes = 0;               // external: wait for this many to subscribe first
  std::vector<std::string> hosted_cavs;  // `coopsim agent`: the CAVs this process runs
  double idle_timeout_s = 30.0;          // `coopsim agent`: stop after no world this long
  PlannerConfig planner;

  void check() const;  // throws coopsim::UsageError naming the option
};

}  // namespace coopsim::agent
