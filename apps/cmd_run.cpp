// `coopsim run`: the embedded closed loop (SUMO in-process or a child, all CAV agents,
// the scorer in one process, DDS carrying every message). Parsing and wiring only:
// jobs/run.hpp does it.
// SIGINT/SIGTERM stop the run after the current step; summary.json is still written, then
// the command exits 130 / 143 (stop_signals.hpp).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "coopsim/jobs/run.hpp"
#include "default_weights.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"
#include "sumo_options.hpp"

namespace coopsim::cli {

namespace {

// "0.412", or "undefined (no CAV-step scored)" as summary.json says.
std::string ap_text(const nlohmann::json& s, const char* key) {
  if (!s.contains(key)) return "undefined";
  const nlohmann::json& ap = s[key];
  if (ap.value("defined", false)) {
    char v[32];
    std::snprintf(v, sizeof v, "%.3f", ap.value("value", 0.0));
    return v;
  }
  return "undefined (" + ap.value("reason", std::string("no reason given")) + ")";
}

void print_summary(const nlohmann::json& s) {
  auto num = [&](const char* a, const char* b) {
    return s.contains(a) && s[a].contains(b) && s[a][b].is_number() ? s[a][b].get<double>() : 0.0;
  };
  std::printf(
      "run summary: method %s, steps %d, sim %.1f s, rtf %.3f, AP@0.5 %s, AP@0.7 %s, "
      "IoU vehicle %.3f road %.3f lane %.3f, %.0f B/msg, partners used %.2f per CAV-step, links "
      "delivered %.2f, collisions %lld, hard brakes %lld%s\n",
      s["method"].get<std::string>().c_str(), s["steps"].get<int>(), s["sim_time_s"].get<double>(),
      s["real_time_factor"].get<double>(), ap_text(s, "ap50").c_str(), ap_text(s, "ap70").c_str(),
      s["seg_iou"]["vehicle"]["iou"].get<double>(), s["seg_iou"]["road"]["iou"].get<double>(),
      s["seg_iou"]["lane"]["iou"].get<double>(), num("messages", "bytes_per_message_mean"),
      num("messages", "partners_used_mean"), num("messages", "links_delivered_fraction"),
      static_cast<long long>(s["safety"]["collisions"].get<std::int64_t>()),
      static_cast<long long>(s["safety"]["hard_brakes"].get<std::int64_t>()),
      s["interrupted"].get<bool>() ? " (interrupted)" : "");
  std::printf("dds: domain %u tag %s\n", s["dds"]["domain"].get<unsigned>(),
              s["dds"]["tag"].get<std::string>().c_str());
  std::fflush(stdout);
}

void run_command(const agent::RunConfig& cfg) {
  const StopSignals signals;
  nlohmann::json s;
  try {
    s = jobs::run_embedded(cfg, signals.flag());
  } catch (const jobs::RunFailed& e) {
    print_summary(e.summary());  // then the one-line error, exit 1
    throw;
  }
  print_summary(s);
  signals.throw_if_interrupted(s["interrupted"].get<bool>());  // after the summary
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto c = std::make_shared<agent::RunConfig>();
  auto* sub = app.add_subcommand("run", torch_command_description("run"));
  sub->add_option("scenario", c->scenario, "scenario manifest (.yaml) or .sumocfg")->required();
  add_perception_options(sub, *c);
  add_dds_options(sub, *c);
  sub->add_option("--cavs", c->cavs, "CAVs: the first N departing vehicles");
  sub->add_option("--cav-rate", c->cav_rate,
                  "CAVs: a penetration rate in (0, 1], seeded by vehicle id");
  add_sumo_options(sub, c->sumo);
  sub->add_option("--steps", c->steps, "steps to run (default: the manifest's duration)");
  sub->add_option("--seed", c->seed, "run seed (SUMO, lidar noise, loss)");
  sub->add_option("--out", c->out_dir, "output directory")->capture_default_str();
  sub->add_option("--weights", c->weights,
                  "checkpoint (default: weights/<method>.pt if shipped; \"random\": untrained)");
  sub->add_option("--threads", c->threads, "worker threads (agents x torch)")
      ->capture_default_str();
  sub->add_flag("--open-loop", c->open_loop, "keep SUMO's control of the CAVs");
  sub->add_option("--png-frames", c->png_frames, "BEV pictures to write")->capture_default_str();
  sub->add_option("--gather-timeout-ms", c->gather_timeout_ms, "wait for partners' messages")
      ->capture_default_str();
  sub->add_option("--ready-timeout-ms", c->ready_timeout_ms, "lockstep barrier timeout")
      ->capture_default_str();
  sub->add_flag("!--no-progress", c->progress, "no progress line");
  sub->add_flag("--external-agents", c->external_agents,
                "distributed: be the bridge + scorer (alias of `coopsim bridge --domain`)");
  sub->add_option("--agent-processes", c->agent_processes,
                  "distributed: wait for this many agent processes before stepping");
  sub->add_option("--db", c->live_db,
                  "live scoring: record the run in this SQLite run store as it goes");
  sub->add_option(
      "--http", c->live_http,
      "live scoring: serve the API + dashboard on HOST:PORT while running (needs --db)");
  sub->callback([c] {
    c->weights = resolve_weights(c->weights, c->method);
    run_command(*c);  // --external-agents: run_embedded is run_bridge's loop
  });
}

}  // namespace coopsim::cli
