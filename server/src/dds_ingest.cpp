// DdsIngest: the listening loop of `coopsim server --domain` (see dds_ingest.hpp).
#include "coopsim/server/dds_ingest.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>
#include <thread>

#include "coopsim/comm/inbox.hpp"
#include "coopsim/common/safe_name.hpp"

namespace coopsim::server {

namespace {
using Clock = std::chrono::steady_clock;

struct Pending {
  comm::WorldMsg world;
  std::map<std::string, comm::PerceptionMsg> perceptions;
  Clock::time_point arrived;
  double wall_s = 0.0;  // since the previous world: the step's wall time
};

bool same_run(const comm::WorldMsg& a, const comm::WorldMsg& b) {
  return a.scenario == b.scenario && a.method == b.method && a.seed == b.seed && b.step > a.step;
}

// Validation window of the server: it may lag behind the agents by many steps (it
// scores after the fact), and a perception can arrive just before its world.
comm::ValidationLimits server_limits() {
  comm::ValidationLimits l;
  l.max_age_steps = 1000;
  l.max_future_steps = 4;
  return l;
}
}  // namespace

struct DdsIngest::Impl {
  Impl(LiveRuns& r, DdsIngestOptions o)
      : runs(r),
        options(std::move(o)),
        participant(options.dds),
        world_in(participant, server_limits(), "server"),
        perception_in(participant, server_limits(), "server") {}

  LiveRuns& runs;
  DdsIngestOptions options;
  comm::Participant participant;
  comm::Inbox<comm::WorldMsg> world_in;
  comm::Inbox<comm::PerceptionMsg> perception_in;
  std::thread thread;
  std::atomic<bool> stopping{false};

  // Loop state (the loop thread only).
  std::int64_t run_id = -1;
  bool have_last = false;
  comm::WorldMsg last_world;  // vehicles cleared: only the run fields and step
  Clock::time_point last_world_at;
  std::map<std::int64_t, Pending> pending;
  std::map<std::int64_t, std::map<std::string, comm::PerceptionMsg>> early;

  mutable std::mutex stats_mu;
  DdsIngestStats stats;

  void loop();
  void on_world(comm::WorldMsg w);
  void on_perception(comm::PerceptionMsg p);
  void emit_ready(bool flush);
  void finish_run();
  template <class F>
  void update_stats(F f) {
    std::lock_guard<std::mutex> lock(stats_mu);
    f(stats);
  }
};

void DdsIngest::Impl::on_world(comm::WorldMsg w) {
  const auto now = Clock::now();
  if (run_id >= 0 && !same_run(last_world, w)) {
    emit_ready(true);
    finish_run();
  }
  if (run_id < 0) {
    try {
      run_id = runs.start(run_info_of(w, "dds domain " + std::to_string(participant.domain_id())));
    } catch (const std::exception& e) {
      spdlog::error("coopsim server: cannot start a run: {}", e.what());
      return;
    }
    spdlog::info("coopsim server: run {} started (scenario {}, method {}, seed {}, step {})",
                 run_id, printable_text(w.scenario), printable_text(w.method), w.seed, w.step);
    update_stats([&](DdsIngestStats& s) { ++s.runs, s.run_id = run_id; });
    have_last = false;
  }
  Pending p;
  p.arrived = now;
  p.wall_s = have_last ? std::chrono::duration<double>(now - last_world_at).count() : 0.0;
  auto e = early.find(w.step);
  if (e != early.end()) p.perceptions = std::move(e->second);
  early.erase(early.begin(), early.upper_bound(w.step));
  last_world = w;
  last_world.vehicles.clear();
  have_last = true;
  last_world_at = now;
  p.world = std::move(w);
  pending[p.world.step] = std::move(p);
}

void DdsIngest::Impl::on_perception(comm::PerceptionMsg p) {
  auto it = pending.find(p.step);
  if (it != pending.end()) {
    it->second.perceptions[p.agent] = std::move(p);
  } else if (run_id >= 0 && have_last && p.step > last_world.step) {
    early[p.step][p.agent] = std::move(p);
  } else {
    update_stats([](DdsIngestStats& s) { ++s.late_perceptions; });
  }
}

// Scores the oldest pending steps that are complete or past their deadline (all of
// them when flushing), in step order.
void DdsIngest::Impl::emit_ready(bool flush) {
  const auto deadline = std::chrono::milliseconds(options.step_deadline_ms);
  while (!pending.empty()) {
    Pending& p = pending.begin()->second;
    bool complete = true;
    for (const auto& v : p.world.vehicles)
      if (v.is_cav && !p.perceptions.count(v.id)) complete = false;
    if (!complete && !flush && Clock::now() - p.arrived < deadline) return;
    std::vector<comm::PerceptionMsg> got;
    for (auto& [agent, msg] : p.perceptions) got.push_back(std::move(msg));
    StepRecord r = assemble_step(p.world, got);
    r.wall_time_s = p.wall_s;
    if (run_id >= 0) {
      try {
        runs.ingest(run_id, r);
        update_stats([](DdsIngestStats& s) { ++s.steps; });
      } catch (const std::exception& e) {
        // LiveRuns dropped the run's scorer (its record ends at the last stored step):
        // the stream's next world starts a new run rather than failing every step.
        spdlog::error("coopsim server: run {} step {}: {}; the run's record ends here", run_id,
                      r.step, e.what());
        run_id = -1;
        have_last = false;
        update_stats([](DdsIngestStats& s) { s.run_id = -1; });
      }
    }
    pending.erase(pending.begin());
  }
}

void DdsIngest::Impl::finish_run() {
  if (run_id < 0) return;
  try {
    runs.finish(run_id, "done");
    spdlog::info("coopsim server: run {} finished", run_id);
  } catch (const std::exception& e) {
    spdlog::error("coopsim server: finishing run {}: {}", run_id, e.what());
  }
  run_id = -1;
  have_last = false;
  early.clear();
  update_stats([](DdsIngestStats& s) { s.run_id = -1; });
}

void DdsIngest::Impl::loop() {
  std::vector<comm::WorldMsg> worlds;
  std::vector<comm::PerceptionMsg> perceptions;
  while (!stopping.load()) {
    world_in.wait(std::chrono::milliseconds(20));
    worlds.clear();
    // Worlds restart at step 0 with each run: no step window for the world itself.
    world_in.take_valid(comm::ValidationContext{0, nullptr}, worlds);
    for (auto& w : worlds) on_world(std::move(w));
    // Known senders: the CAVs of every world still waiting for its perceptions.
    std::set<std::string> cavs;
    for (const auto& [step, p] : pending)
      for (const auto& v : p.world.vehicles)
        if (v.is_cav) cavs.insert(v.id);
    perceptions.clear();
    const std::int64_t current = have_last ? last_world.step : 0;
    perception_in.take_valid(comm::ValidationContext{current, pending.empty() ? nullptr : &cavs},
                             perceptions);
    for (auto& p : perceptions) on_perception(std::move(p));
    emit_ready(false);
    if (run_id >= 0 && pending.empty() &&
        std::chrono::duration<double>(Clock::now() - last_world_at).count() > options.run_idle_s)
      finish_run();
    update_stats([&](DdsIngestStats& s) {
      s.worlds = world_in.accepted(), s.perceptions = perception_in.accepted();
      s.world_drops = world_in.drops(), s.perception_drops = perception_in.drops();
    });
  }
  emit_ready(true);
  finish_run();
}

DdsIngest::DdsIngest(LiveRuns& runs, DdsIngestOptions options)
    : impl_(std::make_unique<Impl>(runs, std::move(options))) {}

DdsIngest::~DdsIngest() {
  stop();
}

void DdsIngest::start() {
  if (impl_->thread.joinable()) return;
  impl_->stopping = false;
  impl_->thread = std::thread([this] { impl_->loop(); });
}

void DdsIngest::stop() {
  impl_->stopping = true;
  if (impl_->thread.joinable()) impl_->thread.join();
}

DdsIngestStats DdsIngest::stats() const {
  std::lock_guard<std::mutex> lock(impl_->stats_mu);
  return impl_->stats;
}

}  // namespace coopsim::server
