#include "run_live.hpp"

#include <spdlog/spdlog.h>

#include <cstdio>

#include <nlohmann/json.hpp>

#include "coopsim/server/dds_ingest.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

RunLive::RunLive(const RunConfig& cfg, const std::string& scenario, std::uint64_t seed) {
  if (cfg.live_db.empty()) return;
  runs_ = std::make_unique<server::LiveRuns>(cfg.live_db, 1);
  if (!cfg.live_http.empty()) {
    http_ = std::make_unique<server::HttpServer>(
        *runs_, server::parse_http_address(cfg.live_http, "--http"));
    const int port = http_->bind();
    std::printf("coopsim run: live dashboard at http://%s:%d/\n",
                server::parse_http_address(cfg.live_http, "--http").host.c_str(), port);
    std::fflush(stdout);
    http_->start_background();
  }
  server::RunInfo info;
  info.scenario = scenario;
  info.method = cfg.method;
  info.config_json = nlohmann::json{{"seed", seed},
                                    {"source", "coopsim run"},
                                    {"out_dir", cfg.out_dir},
                                    {"external_agents", cfg.external_agents}}
                         .dump();
  run_id_ = runs_->start(info);
}

RunLive::~RunLive() {
  if (run_id_ >= 0) {
    try {
      finish("failed");  // not finished explicitly: the run ended by an exception
    } catch (const std::exception& e) {
      spdlog::warn("live run store: {}", e.what());
    }
  }
}

void RunLive::add_step(const comm::WorldMsg& world,
                       const std::map<std::string, comm::PerceptionMsg>& perceptions,
                       const std::map<std::string, server::SegCounts>& seg,
                       const LiveStepExtras& extras) {
  if (!on() || run_id_ < 0) return;
  std::vector<comm::PerceptionMsg> got;
  for (const auto& [agent, pm] : perceptions) got.push_back(pm);
  server::StepRecord r = server::assemble_step(world, got);
  r.step_s = extras.step_s;
  r.wall_time_s = extras.wall_time_s;
  r.safety.collisions = extras.collisions;
  for (server::CavStep& c : r.cavs) {
    c.condition.loss_rate_configured = extras.loss_p;
    c.condition.latency_steps = extras.latency_steps;
    const auto s = seg.find(c.cav_id);
    if (s != seg.end()) c.has_seg = true, c.seg = s->second;
  }
  runs_->ingest(run_id_, r);
}

void RunLive::finish(const std::string& status) {
  if (run_id_ < 0) return;
  const std::int64_t id = run_id_;
  run_id_ = -1;
  runs_->finish(id, status);
  if (http_) http_->stop();
}

}  // namespace coopsim::jobs
