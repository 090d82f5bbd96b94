// The embedded run loop: bridge step -> world on DDS -> all lidars in one cast -> agents
// (publish phase, then collaborate phase, each parallel over agents) -> lockstep barrier
// on coopsim_ready -> controls to SUMO -> scoring of the perception received on DDS.
//
// One DDS participant is shared by all agents and the scorer: a participant per agent
// would add discovery traffic and a thread set per agent for nothing on one host, and
// comm's README notes that a shared participant must keep ignore_own_samples off (each
// agent skips its own samples instead). The messages still go through Cyclone's
// serialization and validation exactly as between processes.
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <thread>

#include "coopsim/agent/agent_host.hpp"
#include "coopsim/agent/agent_runtime.hpp"
#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/agent/lockstep.hpp"
#include "coopsim/agent/run_setup.hpp"
#include "coopsim/agent/run_world_glue.hpp"
#include "coopsim/agent/timings_line.hpp"
#include "coopsim/comm/participant.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/common/build_info.hpp"
#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/interrupted.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/common/safe_name.hpp"
#include "coopsim/core_model/bev.hpp"
#include "coopsim/jobs/run.hpp"
#include "coopsim/raycast/lidar_caster.hpp"
#include "coopsim/raycast/lidar_scene.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/ground_truth.hpp"
#include "coopsim/server/machine_json.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"
#include "run_bev_frame.hpp"
#include "run_live.hpp"
#include "run_scoring.hpp"
#include "run_totals.hpp"
#include "run_unscored.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

namespace {
using Clock = std::chrono::steady_clock;
using nlohmann::json;
namespace fs = std::filesystem;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// What one simulation step carries from stage to stage.
struct StepState {
  Clock::time_point t0;
  const sim_bridge::WorldState* world = nullptr;
  comm::WorldMsg world_msg;
  HostStep host;                       // the CAVs present, their clouds, inputs, results
  std::set<std::string> cav_ids;       // every CAV of the step
  std::map<std::string, size_t> slot;  // CAV id -> index in host.cavs
  std::vector<Pose> sensor_poses;      // [slot]
  std::vector<std::string> late;       // CAVs the barrier did not hear in time
  std::map<std::string, comm::PerceptionMsg> perceptions;  // received on DDS
  std::map<std::string, server::SegCounts> seg_counts;     // for the live store
};

// One embedded run (or the bridge + scorer of a distributed one), stage by stage:
//
//   open (constructor)   setup, DDS participant, barrier, scorer inbox, live store,
//                        SUMO, the agent host, the jsonl files
//   per step:
//     advance_sumo        TraCI step -> WorldState
//     publish_world       coopsim_world (with the run's scenario, method and seed)
//     perceive            every CAV's lidar in one cast, then the agents' two phases
//                         (only the cast when the agents run in other processes)
//     barrier_and_control lockstep on coopsim_ready, the CAVs' speeds to SUMO
//     collect_perception  each ready CAV's perception from DDS
//     score               scorer + perception.jsonl + BEV pictures + live store
//     log_links           connectivity.jsonl and timings.jsonl, totals
//   finish               summary.json
class EmbeddedRun {
 public:
  // Members open in declaration order; two initializers run a step first with the comma
  // operator: the output folder exists before DDS opens, and a distributed bridge waits
  // for its agent processes before SUMO starts.
  EmbeddedRun(const RunConfig& cfg, const RunSetup& setup, const std::atomic<bool>* stop)
      : cfg_(cfg),
        setup_(setup),
        stop_(stop),
        out_(cfg.out_dir),
        steps_(cfg.steps.value_or(setup.manifest.duration_steps)),
        participant_((create_output_dir(cfg.out_dir), participant_config(cfg))),
        lockstep_(participant_, cfg.ready_timeout_ms),
        perception_in_(participant_, {}, "scorer"),
        live_(cfg, setup.manifest.name, setup.seed),  // before SUMO: a bad --http fails early
        bridge_((wait_for_agent_processes(), setup.manifest), bridge_options()),
        host_(setup.world, setup.lidar, setup.ctx, participant_, cfg.threads,
              setup.manifest.step_length_s),
        perception_log_(out_ / "perception.jsonl"),
        connectivity_log_(out_ / "connectivity.jsonl"),
        timings_log_(out_ / "timings.jsonl"),
        scorer_(setup.world, setup.seg),
        progress_("run " + cfg.method, static_cast<std::uint64_t>(steps_), "steps") {
    for (int i = 1; i <= cfg.png_frames; ++i) png_steps_.insert(i * steps_ / (cfg.png_frames + 1));
  }

  int steps() const { return steps_; }
  // "" when a CAV-step was scored, else why none was (run_unscored.hpp).
  std::string unscored_cause() const {
    return unscored_run_cause(cfg_, setup_.manifest, host_.agents_created(),
                              scorer_.cav_steps_scored(), done_);
  }

  // One simulation step through every stage; false when SUMO ended the simulation.
  bool step() {
    StepState st;
    st.t0 = Clock::now();
    auto mark = st.t0;
    auto phase = [&](const char* name) {  // adds the time since the last mark
      const auto now = Clock::now();
      tot_.phase_ms[name] += std::chrono::duration<double, std::milli>(now - mark).count();
      mark = now;
    };
    if (!advance_sumo(st)) return false;
    phase("sumo_ms");
    publish_world(st);
    phase("world_ms");
    perceive(st);
    phase("agents_ms");
    barrier_and_control(st);
    phase("barrier_ms");
    collect_perception(st);
    phase("collect_ms");
    score(st);
    phase("score_ms");
    log_links(st);
    phase("logs_ms");
    tot_.step_ms += ms_since(st.t0);
    ++done_;
    report_progress(st);
    return true;
  }

  json finish(const std::string& error, bool interrupted);

 private:
  void wait_for_agent_processes() {
    if (!cfg_.external_agents || cfg_.agent_processes <= 0) return;
    // In slices, so a stop signal ends the wait within one (it ignored SIGTERM for 60 s
    // and then exited 1 as if it had failed).
    constexpr int kWaitMs = 60000, kSliceMs = 100;
    const auto want = static_cast<std::uint32_t>(cfg_.agent_processes);
    for (int waited_ms = 0;; waited_ms += kSliceMs) {
      if (stop_ && stop_->load())
        throw Interrupted("coopsim bridge --domain", "stopped by a signal while waiting for " +
                                                         std::to_string(cfg_.agent_processes) +
                                                         " agent processes");
      if (lockstep_.wait_for_agents(want, kSliceMs)) break;
      if (waited_ms + kSliceMs >= kWaitMs)
        throw Error("coopsim bridge --domain",
                    "fewer than " + std::to_string(cfg_.agent_processes) +
                        " agent processes subscribed to coopsim_world within 60 s");
    }
    // Let the agents' participants discover each other's feature endpoints too.
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }

  sim_bridge::SimBridgeOptions bridge_options() const {
    sim_bridge::SimBridgeOptions o;
    o.seed = setup_.seed;
    o.cav_count = cfg_.cavs;
    o.cav_rate = cfg_.cav_rate;
    o.set_connection(cfg_.sumo);
    o.stop = stop_;  // a stop signal also ends a wait on a SUMO that does not answer
    o.closed_loop = !cfg_.open_loop;
    o.log_path = (out_ / "sumo.log").string();
    return o;
  }

  bool advance_sumo(StepState& st) {
    st.world = &bridge_.step();
    if (bridge_.ended()) return false;
    sim_time_s_ = st.world->sim_time_s;
    return true;
  }

  void publish_world(StepState& st) {
    st.world_msg = to_world_msg(*st.world);
    st.world_msg.scenario = setup_.manifest.name;  // so `coopsim server --domain` names the run
    st.world_msg.method = cfg_.method;
    st.world_msg.seed = setup_.seed;
    lockstep_.publish_world(st.world_msg);
  }

  void perceive(StepState& st) {
    for (const auto& v : st.world->vehicles)
      if (v.is_cav) {
        st.host.cavs.push_back(&v);
        st.cav_ids.insert(v.id);
      }
    if (cfg_.external_agents)
      host_.cast(*st.world, st.host);
    else
      host_.run(*st.world, st.cav_ids, st.host);
    tot_.raycast_ms += st.host.raycast_ms;
    for (size_t i = 0; i < st.host.cavs.size(); ++i) {
      st.slot[st.host.cavs[i]->id] = i;
      st.sensor_poses.push_back(sensor_pose(st.host.cavs[i]->box, setup_.lidar));
    }
  }

  void barrier_and_control(StepState& st) {
    const int step = st.world->step;
    st.late = lockstep_.wait_ready(step, st.cav_ids);
    tot_.late_ready += st.late.size();
    if (!st.late.empty())
      spdlog::warn("step {}: {} agent(s) not ready in time", step, st.late.size());
    if (const auto now_lost = lockstep_.lost_agents(); now_lost != lost_) {
      for (const auto& id : now_lost)
        if (!lost_.count(id))
          spdlog::warn(
              "step {}: agent {} missed {} barriers in a row: not waited for until it answers "
              "again",
              step, printable_text(id), LockstepBarrier::kLostAfterMisses);
      lost_ = now_lost;
    }
    for (const auto& c : lockstep_.take_controls(step, st.cav_ids))
      if (!cfg_.open_loop && bridge_.is_cav(c.agent) && st.world->find(c.agent))
        bridge_.set_cav_speed(c.agent, c.speed_mps);
  }

  // A ready agent has published its perception before its ready, but between processes
  // the large perception sample may arrive after the small ready one: wait for each
  // ready agent's perception (same deadline as the barrier).
  void collect_perception(StepState& st) {
    const std::set<std::string> late(st.late.begin(), st.late.end());
    size_t want = 0;
    for (const auto& id : st.cav_ids) want += late.count(id) ? 0 : 1;
    const auto deadline = Clock::now() + std::chrono::milliseconds(cfg_.ready_timeout_ms);
    std::vector<comm::PerceptionMsg> got;
    while (true) {
      got.clear();
      perception_in_.take_valid(comm::ValidationContext{st.world->step, &st.cav_ids}, got);
      for (auto& pm : got) {
        if (pm.step != st.world->step || !st.slot.count(pm.agent)) continue;
        // An agent publishes one perception per world: a second one for the same CAV
        // and step is a second publisher claiming that CAV (on a plain domain anyone
        // may; --dds-security refuses it). The first is kept, the other counted.
        if (st.perceptions.count(pm.agent)) {
          note_perception_conflict(pm.agent, st.world->step);
          continue;
        }
        st.perceptions[pm.agent] = std::move(pm);
      }
      if (st.perceptions.size() >= want || Clock::now() >= deadline) break;
      perception_in_.wait(std::chrono::milliseconds(20));
    }
  }

  void note_perception_conflict(const std::string& cav, int step) {
    if (perception_conflicts_[cav]++ > 0) return;
    const std::string id = printable_text(cav);
    spdlog::warn(
        "run: two perception messages for {} at step {}: a second publisher as {} (another "
        "participant, or its agent restarted within the step; kept the first, counted in "
        "summary.json perception_conflicts; --dds-security lets only {}'s certificate "
        "publish as it)",
        id, step, id, id);
  }

  void score(StepState& st) {
    const sim_bridge::WorldState& w = *st.world;
    std::map<std::string, const std::vector<std::string>*> seen;  // each CAV's own hits
    for (const auto& [agent_id, pm] : st.perceptions) seen[agent_id] = &pm.visible_ids;
    for (const auto& [agent_id, pm] : st.perceptions) {
      const size_t i = st.slot.at(pm.agent);
      const std::set<std::string> visible =
          server::scene_visible_ids(pm.agent, pm.partners_used, seen);
      const AgentStepResult* r = i < st.host.results.size() ? &st.host.results[i] : nullptr;
      json line = scorer_.add(pm, st.sensor_poses[i], w, visible,
                              live_.on() ? &st.seg_counts[pm.agent] : nullptr);
      line["step"] = w.step;
      line["agent"] = pm.agent;
      line["partners_used"] = pm.partners_used;
      line["bytes_in"] = pm.bytes_in;
      line["bytes_out"] = pm.bytes_out;
      line["speed_mps"] = st.host.cavs[i]->speed_mps;
      if (r) {
        line["commanded_speed_mps"] = r->plan.speed_mps;
        line["lead_gap_m"] = r->plan.gap_m;
      }
      json boxes = json::array();
      for (const auto& b : pm.boxes)
        boxes.push_back({b.x_m, b.y_m, b.z_m, b.l_m, b.w_m, b.h_m, b.yaw_rad, b.score});
      line["boxes"] = boxes;
      perception_log_.write(line);
      if (i == 0 && png_steps_.count(done_ + 1)) write_picture(st, pm, i, visible);
    }
    scorer_.add_safety(w, setup_.manifest.step_length_s, cfg_.planner.corridor_half_width_m);
    if (live_.on()) {
      LiveStepExtras extras;
      extras.step_s = setup_.manifest.step_length_s;
      extras.wall_time_s = ms_since(st.t0) / 1000.0;
      extras.collisions = static_cast<int>(w.collisions.size());
      extras.loss_p = setup_.ctx.connectivity.loss.p;
      extras.latency_steps = static_cast<int>(setup_.ctx.connectivity.latency_steps);
      live_.add_step(st.world_msg, st.perceptions, st.seg_counts, extras);
    }
  }

  void write_picture(const StepState& st, const comm::PerceptionMsg& pm, size_t i,
                     const std::set<std::string>& visible) {
    const BevPicture pic = bev_picture_of(
        pm, BevFrameSource{&st.slot, &st.host.clouds, &st.sensor_poses, &setup_.world}, setup_.ctx,
        setup_.manifest.step_length_s,
        ground_truth(*st.world, pm.agent, st.sensor_poses[i], visible));
    // The agent id is a SUMO vehicle id (any string): made safe, it stays in out_.
    const std::string name =
        "bev_" + std::to_string(st.world->step) + "_" + safe_file_component(pm.agent) + ".png";
    write_bev_png((out_ / name).string(), pic);
  }

  void log_links(const StepState& st) {
    const int step = st.world->step;
    const std::vector<AgentStepResult>& results = st.host.results;
    json links = json::array(), drops = json::object();
    for (size_t i = 0; i < results.size(); ++i) {
      const AgentStepResult& r = results[i];
      const std::string& id = st.host.cavs[i]->id;
      for (const LinkRecord& l : r.links) {
        links.push_back({{"receiver", id},
                         {"sender", l.sender},
                         {"capture_step", l.capture_step},
                         {"outcome", comm::to_string(l.outcome)},
                         {"distance_m", l.distance_m}});
      }
      tot_.add_agent_step(id, r);
      json t = {{"step", step}, {"agent", id}, {"raycast_all_ms", st.host.raycast_ms}};
      for (const auto& [stage, ms] : r.timings_ms) t[stage] = ms;
      add_message_fields(t, r);
      timings_log_.write(t);
      if (r.drops.total()) drops[id] = drops_json(r.drops);
    }
    connectivity_log_.write({{"step", step},
                             {"links", links},
                             {"invalid_dropped", drops},
                             {"expected", results.empty() ? 0 : results[0].expected},
                             {"not_ready", st.late}});
    perception_log_.flush();
    connectivity_log_.flush();
    timings_log_.flush();
  }

  void report_progress(const StepState& st) {
    if (!cfg_.progress) return;
    const double wall = std::chrono::duration<double>(Clock::now() - t_run_).count();
    char extra[200];
    std::snprintf(extra, sizeof extra, "t=%.1fs rtf=%.3f msgs=%llu KB/msg=%.1f AP@0.7=%.3f",
                  st.world->sim_time_s, wall > 0 ? st.world->sim_time_s / wall : 0.0,
                  static_cast<unsigned long long>(tot_.messages_out),
                  tot_.bytes_per_message.count() ? tot_.bytes_per_message.mean() / 1024.0 : 0.0,
                  scorer_.ap(0.7).value);
    progress_.update(static_cast<std::uint64_t>(done_), extra);
  }

  const RunConfig& cfg_;
  const RunSetup& setup_;
  const std::atomic<bool>* stop_;
  const fs::path out_;
  const int steps_;
  comm::Participant participant_;
  LockstepBarrier lockstep_;
  comm::Inbox<comm::PerceptionMsg> perception_in_;
  std::map<std::string, std::int64_t> perception_conflicts_;  // CAV -> second messages
  RunLive live_;
  sim_bridge::SimBridge bridge_;
  AgentHost host_;
  Jsonl perception_log_, connectivity_log_, timings_log_;
  RunScorer scorer_;
  RunTotals tot_;
  std::set<int> png_steps_;
  ProgressLine progress_;
  const Clock::time_point t_run_ = Clock::now();
  int done_ = 0;
  double sim_time_s_ = 0.0;
  std::set<std::string> lost_;  // agents the barrier gave up waiting for
};

json EmbeddedRun::finish(const std::string& error, bool interrupted) {
  if (cfg_.progress) progress_.finish();
  const double wall_s = std::chrono::duration<double>(Clock::now() - t_run_).count();
  const comm::ConnectivityConfig& conn = setup_.ctx.connectivity;
  const raycast::LidarConfig& lidar = setup_.lidar;
  json summary = scorer_.summary();
  summary["scenario"] = setup_.manifest.name;
  summary["method"] = cfg_.method;
  summary["closed_loop"] = !cfg_.open_loop;
  summary["steps"] = done_;
  summary["steps_requested"] = steps_;
  summary["seed"] = setup_.seed;
  summary["sim_time_s"] = sim_time_s_;
  summary["wall_s"] = wall_s;
  summary["real_time_factor"] = wall_s > 0 ? sim_time_s_ / wall_s : 0.0;
  summary["threads"] = cfg_.threads;
  summary["dds"] = {{"domain", cfg_.domain_id}, {"tag", cfg_.domain_tag}};
  if (participant_.secured()) summary["dds"]["security"] = participant_.identity();
  summary["cpu"] = {{"model", cpu_model_name()},
                    {"isa_detected", cpu_isa_name(cpu_isa_detected())},
                    {"isa_in_use", cpu_isa_name(cpu_isa_in_use())},
                    {"isa_capped", cpu_isa_capped()}};
  summary["git_commit"] = build_commit();  // what built this binary; "+dirty" if uncommitted
  summary["machine"] = server::this_machine_json();
  summary["torch_threads_per_agent"] = setup_.ctx.torch_threads;
  summary["cavs_seen"] = host_.agents_created();
  summary["external_agents"] = cfg_.external_agents;
  summary["lidar"] = {{"channels", lidar.channels()}, {"azimuth_steps", lidar.azimuth_steps}};
  summary["connectivity"] = {{"range_m", conn.range_m},
                             {"max_partners", conn.max_partners},
                             {"loss_p", conn.loss.p},
                             {"loss_model", static_cast<int>(conn.loss.model)},
                             {"latency_steps", conn.latency_steps},
                             {"budget_bytes_per_step", conn.budget_bytes_per_step},
                             {"budget_policy", comm::to_string(conn.budget_policy)},
                             {"outages", conn.outages.size()}};
  tot_.add_to_summary(summary, done_);
  summary["perception_conflicts"] = perception_conflicts_;  // {} when nobody impersonated
  summary["interrupted"] = interrupted;
  summary["ended_by_sumo"] = bridge_.ended();
  summary["bridge_collisions"] = bridge_.stats().collisions;
  if (!error.empty()) summary["error"] = error;
  if (live_.on()) live_.finish(!error.empty() ? "failed" : interrupted ? "interrupted" : "done");
  try {
    bridge_.close();
  } catch (const std::exception& e) {
    spdlog::warn("closing SUMO: {}", e.what());
  }
  const fs::path p = out_ / "summary.json";
  std::ofstream f(p);
  f << summary.dump(2) << '\n';
  if (!f) throw Error(p.string(), "cannot write the summary");
  return summary;
}

}  // namespace

json run_embedded(const RunConfig& config, const std::atomic<bool>* stop) {
  config.check();
  // Run isolation: an embedded run alone on its DDS scope unless told otherwise. The
  // bridge of a distributed run keeps the tag it was given (its agents need it).
  RunConfig cfg = config;
  if (cfg.domain_tag.empty() && !cfg.external_agents) cfg.domain_tag = unique_run_tag();
  const RunSetup setup = make_run_setup(cfg);
  EmbeddedRun run(cfg, setup, stop);
  std::string error;
  int done = 0;
  try {
    while (done < run.steps() && !(stop && stop->load()) && run.step()) ++done;
  } catch (const Interrupted&) {
    // A stop signal while SUMO had not answered: the run ends interrupted, not failed.
  } catch (const Error& e) {
    error = e.what();  // kept in the summary; everything written so far stays
  }
  const bool interrupted = stop && stop->load();
  // The bridge of a distributed run scores what its agent processes send; that no CAV
  // appeared is the embedded run's to judge.
  if (error.empty() && !interrupted && !cfg.external_agents) error = run.unscored_cause();
  json summary = run.finish(error, interrupted);
  if (!error.empty())
    throw RunFailed(cfg.external_agents ? "coopsim bridge" : "coopsim run", error, summary);
  return summary;
}

RunFailed::RunFailed(std::string where, const std::string& what, const json& summary)
    : Error(std::move(where), what), summary_(std::make_shared<const json>(summary)) {}

json run_bridge(const RunConfig& config, const std::atomic<bool>* stop) {
  RunConfig c = config;
  c.external_agents = true;
  return run_embedded(c, stop);
}

}  // namespace coopsim::jobs
