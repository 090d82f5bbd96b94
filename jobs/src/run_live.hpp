#pragma once
// The embedded run's live server (`coopsim run --db FILE [--http HOST:PORT]`): the
// server core (LiveRuns, and HttpServer when asked) inside the run process, fed each
// step from what the run's scorer saw, so the dashboard updates while the run goes and
// the stored record scores the same frames as summary.json (same GT, visibility,
// frame order). Off (every call a no-op) when cfg.live_db is empty.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "coopsim/agent/run_config.hpp"
#include "coopsim/comm/messages.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/server/live_scorer_runs.hpp"

namespace coopsim::jobs {

struct LiveStepExtras {
  double step_s = 0.1, wall_time_s = 0.0;
  int collisions = 0;
  double loss_p = 0.0;
  int latency_steps = 0;
};

class RunLive {
 public:
  // Opens the store, starts the run record and the HTTP server (Error when the
  // address cannot be bound, before SUMO starts).
  RunLive(const agent::RunConfig& cfg, const std::string& scenario, std::uint64_t seed);
  ~RunLive();
  bool on() const { return runs_ != nullptr; }

  void add_step(const comm::WorldMsg& world,
                const std::map<std::string, comm::PerceptionMsg>& perceptions,
                const std::map<std::string, server::SegCounts>& seg, const LiveStepExtras& extras);
  void finish(const std::string& status);  // exact rows, status; stops HTTP

 private:
  std::unique_ptr<server::LiveRuns> runs_;
  std::unique_ptr<server::HttpServer> http_;
  std::int64_t run_id_ = -1;
};

}  // namespace coopsim::jobs
