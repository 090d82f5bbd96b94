// `coopsim agent`: the CAV agents of a distributed run in their own process. They
// follow coopsim_world from the bridge (`coopsim run --external-agents`), run exactly
// the embedded run's agent code (AgentHost), and answer coopsim_perception,
// coopsim_control and coopsim_ready. Same seed, same messages -> same results as the
// embedded run: lidar noise is seeded per instance id (numbered alike in every
// process from the world's vehicle order) and the connectivity draws are a pure hash.
#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>

#include "coopsim/agent/agent_host.hpp"
#include "coopsim/agent/agent_process.hpp"
#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/agent/run_setup.hpp"
#include "coopsim/agent/timings_line.hpp"
#include "coopsim/comm/inbox.hpp"
#include "coopsim/comm/participant.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"

namespace coopsim::agent {

namespace {
using Clock = std::chrono::steady_clock;
using nlohmann::json;
namespace fs = std::filesystem;
}  // namespace

json run_agent_process(const RunConfig& cfg, const std::atomic<bool>* stop) {
  cfg.check();
  if (cfg.hosted_cavs.empty()) throw UsageError("--cavs", "name the CAV ids this agent runs");
  const RunSetup setup = make_run_setup(cfg, static_cast<int>(cfg.hosted_cavs.size()));
  const fs::path out(cfg.out_dir);
  create_output_dir(cfg.out_dir);
  comm::Participant participant(participant_config(cfg));
  AgentHost host(setup.world, setup.lidar, setup.ctx, participant, cfg.threads,
                 setup.manifest.step_length_s);
  host.prepare(cfg.hosted_cavs);
  // Subscribed last: the bridge starts stepping once it sees this reader.
  comm::ValidationLimits world_limits;
  world_limits.max_age_steps = 1 << 30;  // order is checked here, not by age
  comm::Inbox<comm::WorldMsg> worlds(participant, world_limits, "agent");

  std::ofstream perception(out / "perception.jsonl"), connectivity(out / "connectivity.jsonl"),
      timings(out / "timings.jsonl");
  if (!perception || !connectivity || !timings)
    throw Error(cfg.out_dir, "cannot open the jsonl files for writing");
  const std::set<std::string> mine(cfg.hosted_cavs.begin(), cfg.hosted_cavs.end());
  const int steps = cfg.steps.value_or(setup.manifest.duration_steps);
  std::int64_t last_step = 0;
  int done = 0;
  std::uint64_t messages_out = 0;
  std::int64_t worlds_skipped = 0;  // stale worlds passed over to run the newest
  std::string error;
  auto last_world = Clock::now();
  std::vector<comm::WorldMsg> got;
  try {
    // Until the world of the run's last step (steps are numbered 1..N by the bridge), not
    // a count of steps done: an agent restarted mid-run, or one that skipped worlds
    // while cut off, still ends with the run.
    while (last_step < steps && !(stop && stop->load())) {
      got.clear();
      worlds.take_valid(comm::ValidationContext{last_step, nullptr}, got);
      if (got.empty()) {
        const double idle = std::chrono::duration<double>(Clock::now() - last_world).count();
        if (idle > cfg.idle_timeout_s) break;
        worlds.wait(std::chrono::milliseconds(100));
        continue;
      }
      last_world = Clock::now();
      std::sort(got.begin(), got.end(),
                [](const comm::WorldMsg& a, const comm::WorldMsg& b) { return a.step < b.step; });
      // Only the newest world is worth running: the bridge has already moved past the
      // older ones (it waited ready_timeout_ms for them and went on). They queue up
      // after a partition heals, and a restarted agent finds the last worlds in the
      // transient-local history; running each would keep it behind for as many steps.
      // In lockstep (no fault) there is one world at a time, so nothing is skipped.
      while (got.size() > 1 && got.back().step > last_step) {
        if (got.front().step > last_step) ++worlds_skipped;
        got.erase(got.begin());
      }
      for (const comm::WorldMsg& m : got) {
        if (m.step <= last_step) continue;  // a repeat (transient-local history)
        last_step = m.step;
        const sim_bridge::WorldState w = from_world_msg(m);
        HostStep hs;
        std::set<std::string> cav_ids;
        for (const auto& v : w.vehicles) {
          if (!v.is_cav) continue;
          cav_ids.insert(v.id);
          if (mine.count(v.id)) hs.cavs.push_back(&v);
        }
        host.run(w, cav_ids, hs);
        json links = json::array();
        for (size_t i = 0; i < hs.results.size(); ++i) {
          const AgentStepResult& r = hs.results[i];
          const std::string& id = hs.cavs[i]->id;
          messages_out += r.messages_out;
          for (const LinkRecord& l : r.links)
            links.push_back({{"receiver", id},
                             {"sender", l.sender},
                             {"capture_step", l.capture_step},
                             {"outcome", comm::to_string(l.outcome)},
                             {"distance_m", l.distance_m}});
          json boxes = json::array();
          for (const BevBox& b : r.boxes)
            boxes.push_back(
                {b.x_m, b.y_m, b.z_m, b.length_m, b.width_m, b.height_m, b.yaw_rad, b.score});
          perception << json{{"step", w.step},
                             {"agent", id},
                             {"partners_used", r.partners_used},
                             {"bytes_in", r.bytes_in},
                             {"bytes_out", r.bytes_out},
                             {"speed_mps", hs.cavs[i]->speed_mps},
                             {"commanded_speed_mps", r.plan.speed_mps},
                             {"boxes", boxes}}
                            .dump()
                     << '\n';
          json t = {{"step", w.step}, {"agent", id}, {"raycast_all_ms", hs.raycast_ms}};
          for (const auto& [stage, ms] : r.timings_ms) t[stage] = ms;
          add_message_fields(t, r);
          timings << t.dump() << '\n';
        }
        connectivity << json{{"step", w.step}, {"links", links}}.dump() << '\n';
        perception.flush();
        connectivity.flush();
        timings.flush();
        ++done;
      }
    }
  } catch (const Error& e) {
    error = e.what();
  }
  // The last step's perception is large and fragmented: exiting right after the write
  // could take it with the process (seen under ASan load), so wait for the acks.
  const bool flushed = host.flush(std::chrono::seconds(5));
  if (!flushed) spdlog::warn("agent: not every reader acknowledged the last samples within 5 s");
  json summary = {{"role", "agent"},
                  {"cavs", cfg.hosted_cavs},
                  {"steps", done},
                  {"last_step", last_step},
                  {"messages_sent", messages_out},
                  {"invalid_worlds_dropped", worlds.drops().total()},
                  {"worlds_skipped", worlds_skipped},
                  {"interrupted", stop && stop->load()}};
  if (!error.empty()) summary["error"] = error;
  std::ofstream(out / "summary.json") << summary.dump(2) << '\n';
  if (!error.empty()) throw Error("coopsim agent", error);
  return summary;
}

}  // namespace coopsim::agent
