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
#include "coopsim/comm/participant.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/core_model/bev.hpp"
#include "coopsim/jobs/run.hpp"
#include "coopsim/raycast/lidar_caster.hpp"
#include "coopsim/raycast/lidar_scene.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "run_bev_frame.hpp"
#include "run_live.hpp"
#include "run_scoring.hpp"
#include "run_totals.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

namespace {
using Clock = std::chrono::steady_clock;
using nlohmann::json;
namespace fs = std::filesystem;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

int expected_cavs(const RunConfig& cfg, const sim_bridge::ScenarioManifest& m) {
  if (cfg.cavs) return *cfg.cavs;
  if (m.cavs.mode == sim_bridge::CavMode::kIds) return static_cast<int>(m.cavs.ids.size());
  if (m.cavs.mode == sim_bridge::CavMode::kCount) return m.cavs.count;
  return 8;
}

}  // namespace

json run_embedded(const RunConfig& config, const std::atomic<bool>* stop) {
  config.check();
  // Run isolation: an embedded run alone on its DDS scope unless told otherwise. The
  // bridge of a distributed run keeps the tag it was given (its agents need it).
  RunConfig cfg = config;
  if (cfg.domain_tag.empty() && !cfg.external_agents) cfg.domain_tag = unique_run_tag();
  const sim_bridge::ScenarioManifest probe = sim_bridge::load_scenario(cfg.scenario);
  const RunSetup setup = make_run_setup(cfg, expected_cavs(cfg, probe));
  const sim_bridge::ScenarioManifest& manifest = setup.manifest;
  const int steps = cfg.steps.value_or(manifest.duration_steps);
  const std::uint64_t seed = setup.seed;
  const raycast::LidarConfig& lidar = setup.lidar;
  const comm::ConnectivityConfig& conn = setup.ctx.connectivity;
  const sim_bridge::StaticWorld& world = setup.world;
  const AgentContext& ctx = setup.ctx;
  const sim_bridge::SegConfig& seg_config = setup.seg;
  const fs::path out(cfg.out_dir);
  create_output_dir(cfg.out_dir);
  comm::Participant participant(participant_config(cfg));
  LockstepBarrier lockstep(participant, cfg.ready_timeout_ms);
  comm::Inbox<comm::PerceptionMsg> perception_in(participant, {}, "scorer");
  RunLive live(cfg, manifest.name, seed);  // before SUMO: a bad --http fails early

  sim_bridge::SimBridgeOptions bopts;
  bopts.seed = seed;
  bopts.cav_count = cfg.cavs;
  bopts.closed_loop = !cfg.open_loop;
  bopts.log_path = (out / "sumo.log").string();
  if (cfg.external_agents && cfg.agent_processes > 0) {
    if (!lockstep.wait_for_agents(static_cast<std::uint32_t>(cfg.agent_processes), 60000))
      throw Error("coopsim bridge --domain",
                  "fewer than " + std::to_string(cfg.agent_processes) +
                      " agent processes subscribed to coopsim_world within 60 s");
    // Let the agents' participants discover each other's feature endpoints too.
    std::this_thread::sleep_for(std::chrono::seconds(1));
  }
  sim_bridge::SimBridge bridge(manifest, bopts);
  AgentHost host(world, lidar, ctx, participant, cfg.threads, manifest.step_length_s);

  Jsonl perception_log(out / "perception.jsonl"), connectivity_log(out / "connectivity.jsonl"),
      timings_log(out / "timings.jsonl");
  RunScorer scorer(world, seg_config);
  RunTotals tot;
  std::vector<int> png_steps;
  for (int i = 1; i <= cfg.png_frames; ++i) png_steps.push_back(i * steps / (cfg.png_frames + 1));
  ProgressLine progress("run " + cfg.method, static_cast<std::uint64_t>(steps), "steps");
  const auto t_run = Clock::now();
  std::string error;
  int done = 0;
  double sim_time_s = 0.0;
  std::set<std::string> lost;  // agents the barrier gave up waiting for
  try {
    while (done < steps && !(stop && stop->load())) {
      const auto t_step = Clock::now();
      const sim_bridge::WorldState& w = bridge.step();
      if (bridge.ended()) break;
      sim_time_s = w.sim_time_s;
      comm::WorldMsg world_msg = to_world_msg(w);
      world_msg.scenario = manifest.name;  // so a `coopsim server --domain` can name the run
      world_msg.method = cfg.method;
      world_msg.seed = seed;
      lockstep.publish_world(world_msg);

      // Every CAV's lidar in one parallel cast, then the agents (unless they run in
      // other processes: then this is the bridge and scorer of a distributed run).
      HostStep hs;
      std::set<std::string> cav_ids;
      for (const auto& v : w.vehicles)
        if (v.is_cav) {
          hs.cavs.push_back(&v);
          cav_ids.insert(v.id);
        }
      if (cfg.external_agents)
        host.cast(w, hs);
      else
        host.run(w, cav_ids, hs);
      tot.raycast_ms += hs.raycast_ms;
      const double raycast_ms = hs.raycast_ms;
      const std::vector<PointCloud>& clouds = hs.clouds;
      const std::set<std::string>& visible = hs.visible;
      std::vector<AgentStepInput> inputs(hs.cavs.size());
      std::vector<Pose> sensor_poses;
      for (size_t i = 0; i < hs.cavs.size(); ++i) {
        inputs[i].sensor_pose = sensor_pose(hs.cavs[i]->box, lidar);
        sensor_poses.push_back(inputs[i].sensor_pose);
      }
      const std::vector<AgentStepResult>& results = hs.results;
      std::vector<std::string> order;
      for (const auto* v : hs.cavs) order.push_back(v->id);

      // Lockstep barrier: every live agent's ready, or the timeout (reported).
      const std::vector<std::string> late = lockstep.wait_ready(w.step, cav_ids);
      tot.late_ready += late.size();
      if (!late.empty())
        spdlog::warn("step {}: {} agent(s) not ready in time", w.step, late.size());
      if (const auto now_lost = lockstep.lost_agents(); now_lost != lost) {
        for (const auto& id : now_lost)
          if (!lost.count(id))
            spdlog::warn(
                "step {}: agent {} missed {} barriers in a row: not waited for until it "
                "answers again",
                w.step, id, LockstepBarrier::kLostAfterMisses);
        lost = now_lost;
      }
      for (const auto& c : lockstep.take_controls(w.step, cav_ids))
        if (!cfg.open_loop && bridge.is_cav(c.agent) && w.find(c.agent))
          bridge.set_cav_speed(c.agent, c.speed_mps);

      // Scoring of what the agents published.
      std::map<std::string, size_t> slot;
      for (size_t i = 0; i < order.size(); ++i) slot[order[i]] = i;
      // A ready agent has published its perception before its ready, but between
      // processes the large perception sample may arrive after the small ready one:
      // wait for each ready agent's perception (same deadline as the barrier).
      std::map<std::string, comm::PerceptionMsg> this_step;
      {
        const std::set<std::string> late_set(late.begin(), late.end());
        size_t want = 0;
        for (const auto& id : cav_ids) want += late_set.count(id) ? 0 : 1;
        const auto deadline = Clock::now() + std::chrono::milliseconds(cfg.ready_timeout_ms);
        std::vector<comm::PerceptionMsg> got;
        while (true) {
          got.clear();
          perception_in.take_valid(comm::ValidationContext{w.step, &cav_ids}, got);
          for (auto& pm : got)
            if (pm.step == w.step && slot.count(pm.agent)) this_step[pm.agent] = std::move(pm);
          if (this_step.size() >= want || Clock::now() >= deadline) break;
          perception_in.wait(std::chrono::milliseconds(20));
        }
      }
      std::map<std::string, server::SegCounts> seg_counts;
      for (const auto& [agent_id, pm] : this_step) {
        auto s = slot.find(pm.agent);
        const size_t i = s->second;
        const AgentStepResult* r = i < results.size() ? &results[i] : nullptr;
        json line = scorer.add(pm, inputs[i].sensor_pose, w, visible,
                               live.on() ? &seg_counts[pm.agent] : nullptr);
        line["step"] = w.step;
        line["agent"] = pm.agent;
        line["partners_used"] = pm.partners_used;
        line["bytes_in"] = pm.bytes_in;
        line["bytes_out"] = pm.bytes_out;
        line["speed_mps"] = hs.cavs[i]->speed_mps;
        if (r) {
          line["commanded_speed_mps"] = r->plan.speed_mps;
          line["lead_gap_m"] = r->plan.gap_m;
        }
        json boxes = json::array();
        for (const auto& b : pm.boxes)
          boxes.push_back({b.x_m, b.y_m, b.z_m, b.l_m, b.w_m, b.h_m, b.yaw_rad, b.score});
        line["boxes"] = boxes;
        perception_log.write(line);
        if (!png_steps.empty() && i == 0 &&
            std::find(png_steps.begin(), png_steps.end(), done + 1) != png_steps.end()) {
          const BevPicture pic = bev_picture_of(
              pm, BevFrameSource{&slot, &clouds, &sensor_poses}, ctx.model.bev.grid, ctx.mask_grid,
              ground_truth(w, pm.agent, inputs[i].sensor_pose, visible));
          write_bev_png(
              (out / ("bev_" + std::to_string(w.step) + "_" + pm.agent + ".png")).string(), pic);
        }
      }
      scorer.add_safety(w, manifest.step_length_s, cfg.planner.corridor_half_width_m);
      if (live.on()) {
        LiveStepExtras extras;
        extras.step_s = manifest.step_length_s;
        extras.wall_time_s = ms_since(t_step) / 1000.0;
        extras.collisions = static_cast<int>(w.collisions.size());
        extras.loss_p = conn.loss.p;
        extras.latency_steps = static_cast<int>(conn.latency_steps);
        live.add_step(world_msg, this_step, visible, seg_counts, extras);
      }

      // Connectivity and timings of the step.
      json links = json::array();
      for (size_t i = 0; i < results.size(); ++i) {
        const AgentStepResult& r = results[i];
        const std::string& id = order[i];
        for (const LinkRecord& l : r.links) {
          links.push_back({{"receiver", id},
                           {"sender", l.sender},
                           {"capture_step", l.capture_step},
                           {"outcome", comm::to_string(l.outcome)},
                           {"distance_m", l.distance_m}});
        }
        tot.add_agent_step(id, r);
        json t = {{"step", w.step}, {"agent", id}, {"raycast_all_ms", raycast_ms}};
        for (const auto& [stage, ms] : r.timings_ms) t[stage] = ms;
        timings_log.write(t);
      }
      json drops = json::object();
      for (size_t i = 0; i < results.size(); ++i)
        if (results[i].drops.total()) drops[order[i]] = drops_json(results[i].drops);
      connectivity_log.write({{"step", w.step},
                              {"links", links},
                              {"invalid_dropped", drops},
                              {"expected", results.empty() ? 0 : results[0].expected},
                              {"not_ready", late}});
      perception_log.flush();
      connectivity_log.flush();
      timings_log.flush();
      tot.step_ms += ms_since(t_step);
      ++done;

      const double wall = std::chrono::duration<double>(Clock::now() - t_run).count();
      const server::ApResult ap = scorer.ap(0.7);
      char extra[200];
      std::snprintf(
          extra, sizeof extra, "t=%.1fs rtf=%.3f msgs=%llu KB/msg=%.1f AP@0.7=%.3f", w.sim_time_s,
          wall > 0 ? w.sim_time_s / wall : 0.0, static_cast<unsigned long long>(tot.messages_out),
          tot.bytes_per_message.count() ? tot.bytes_per_message.mean() / 1024.0 : 0.0, ap.value);
      if (cfg.progress) progress.update(static_cast<std::uint64_t>(done), extra);
    }
  } catch (const Error& e) {
    error = e.what();
  }
  if (cfg.progress) progress.finish();
  const double wall_s = std::chrono::duration<double>(Clock::now() - t_run).count();

  json summary = scorer.summary();
  summary["scenario"] = manifest.name;
  summary["method"] = cfg.method;
  summary["closed_loop"] = !cfg.open_loop;
  summary["steps"] = done;
  summary["steps_requested"] = steps;
  summary["seed"] = seed;
  summary["sim_time_s"] = sim_time_s;
  summary["wall_s"] = wall_s;
  summary["real_time_factor"] = wall_s > 0 ? sim_time_s / wall_s : 0.0;
  summary["threads"] = cfg.threads;
  summary["dds"] = {{"domain", cfg.domain_id}, {"tag", cfg.domain_tag}};
  summary["cpu"] = {{"model", cpu_model_name()},
                    {"isa_detected", cpu_isa_name(cpu_isa_detected())},
                    {"isa_in_use", cpu_isa_name(cpu_isa_in_use())},
                    {"isa_capped", cpu_isa_capped()}};
  summary["torch_threads_per_agent"] = ctx.torch_threads;
  summary["cavs_seen"] = host.agents_created();
  summary["external_agents"] = cfg.external_agents;
  summary["lidar"] = {{"channels", lidar.channels()}, {"azimuth_steps", lidar.azimuth_steps}};
  summary["connectivity"] = {
      {"range_m", conn.range_m},
      {"max_partners", conn.max_partners},
      {"loss_p", conn.loss.p},
      {"loss_model", static_cast<int>(conn.loss.model)},
      {"latency_steps", conn.latency_steps},
      {"budget_bytes_per_step", conn.budget_bytes_per_step},
      {"budget_policy", conn.budget_policy == comm::BudgetPolicy::drop ? "drop" : "lower_ratio"},
      {"outages", conn.outages.size()}};
  tot.add_to_summary(summary, done);
  summary["interrupted"] = stop && stop->load();
  summary["ended_by_sumo"] = bridge.ended();
  summary["bridge_collisions"] = bridge.stats().collisions;
  if (!error.empty()) summary["error"] = error;
  if (live.on())
    live.finish(!error.empty() ? "failed" : (stop && stop->load()) ? "interrupted" : "done");
  try {
    bridge.close();
  } catch (const std::exception& e) {
    spdlog::warn("closing SUMO: {}", e.what());
  }
  {
    const fs::path p = out / "summary.json";
    std::ofstream f(p);
    f << summary.dump(2) << '\n';
    if (!f) throw Error(p.string(), "cannot write the summary");
  }
  if (!error.empty()) throw Error(cfg.external_agents ? "coopsim bridge" : "coopsim run", error);
  return summary;
}

json run_bridge(const RunConfig& config, const std::atomic<bool>* stop) {
  RunConfig c = config;
  c.external_agents = true;
  return run_embedded(c, stop);
}

}  // namespace coopsim::jobs
