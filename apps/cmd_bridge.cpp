// `coopsim bridge`: run SUMO headless (or attach to one) through our TraCI client,
// step it, optionally write an FCD-like trace, and summarise the run.
//
// With --domain it is the bridge of a distributed run instead: agent::run_bridge (the
// embedded run's loop with the agents in `coopsim agent` processes) publishes the
// world, runs the lockstep barrier, applies the agents' controls and scores their
// perception; it writes what `coopsim run` writes.
//
// Results are written as they come: the trace is flushed per step, SUMO's log goes to
// <out>/sumo.log, and summary.json is written on every exit path that has a bridge,
// including SIGINT/SIGTERM (the run stops cleanly) and SUMO dying mid-run (the
// summary records the error, then the command exits 1).
#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "coopsim/agent/run.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "coopsim/sim_bridge/trace_writer.hpp"
#include "run_options.hpp"

namespace coopsim::cli {

namespace {

volatile std::sig_atomic_t g_stop_signal = 0;
std::atomic<bool> g_stop_flag{false};  // the same, for agent::run_bridge (lock-free)

extern "C" void on_stop_signal(int sig) {
  g_stop_signal = sig;
  g_stop_flag.store(true);
}

// Installs SIGINT/SIGTERM handlers for the run and restores the old ones after it.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    g_stop_flag.store(false);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

struct BridgeArgs {
  std::string scenario, trace, traci, out, sumo;
  std::optional<int> steps, cavs;
  std::optional<std::uint64_t> seed;
  std::optional<double> step_length_s;
  int order = 0;
  bool closed_loop = false;
  bool subscribe_static = false;
  // --domain: the distributed bridge (RunConfig carries every setting of that mode).
  agent::RunConfig run;
  CLI::Option* domain = nullptr;
  std::vector<CLI::Option*> plain_only, domain_only;  // options of one mode only
};

// CPU seconds (user + sys) of this process, or of its reaped children (SUMO).
double cpu_s(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void write_summary(const std::string& out_dir, const nlohmann::json& summary) {
  if (out_dir.empty()) return;
  const std::string path = (std::filesystem::path(out_dir) / "summary.json").string();
  std::ofstream f(path);
  f << summary.dump(2) << "\n";
  if (!f) throw Error(path, "cannot write the summary");
}

void run_bridge(const BridgeArgs& a) {
  const sim_bridge::ScenarioManifest manifest = sim_bridge::load_scenario(a.scenario);
  const int steps = a.steps.value_or(manifest.duration_steps);
  if (steps <= 0) throw UsageError("--steps", "must be > 0");
  if (!a.out.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(a.out, ec);
    if (ec) throw Error(a.out, "cannot create output directory: " + ec.message());
  }
  sim_bridge::SimBridgeOptions opts;
  opts.sumo_binary = a.sumo;
  opts.traci_address = a.traci;
  opts.seed = a.seed;
  opts.step_length_s = a.step_length_s;
  opts.cav_count = a.cavs;
  opts.client_order = a.order;
  opts.closed_loop = a.closed_loop;
  opts.static_attributes_once = !a.subscribe_static;
  if (!a.out.empty()) opts.log_path = (std::filesystem::path(a.out) / "sumo.log").string();

  StopSignals signals;
  sim_bridge::SimBridge bridge(manifest, opts);
  std::unique_ptr<sim_bridge::TraceWriter> trace;
  if (!a.trace.empty()) trace = std::make_unique<sim_bridge::TraceWriter>(a.trace);

  ProgressLine progress("bridge", static_cast<std::uint64_t>(steps), "steps");
  std::string error;
  int done = 0;
  try {
    while (done < steps && g_stop_signal == 0) {
      const sim_bridge::WorldState& w = bridge.step();
      if (bridge.ended()) break;
      ++done;
      if (trace) trace->write(w);
      char extra[96];
      std::snprintf(extra, sizeof extra, "t=%.1fs vehicles=%zu", w.sim_time_s, w.vehicles.size());
      progress.update(static_cast<std::uint64_t>(done), extra);
    }
  } catch (const Error& e) {
    error = e.what();
  }
  const double wall_s = progress.elapsed_s();
  progress.finish();
  const sim_bridge::BridgeStats s = bridge.stats();
  nlohmann::json summary = {
      {"scenario", manifest.name},
      {"steps", done},
      {"sim_time_s", bridge.world().sim_time_s},
      {"vehicles_seen", s.vehicles_seen},
      {"max_concurrent", s.max_concurrent},
      {"collisions", s.collisions},
      {"cavs", s.cavs},
      {"wall_s", wall_s},
      {"steps_per_s", wall_s > 0.0 ? done / wall_s : 0.0},
      {"traci_time_s", s.traci_time_s},
      {"ended_by_sumo", bridge.ended()},
      {"interrupted", g_stop_signal != 0},
      {"sumo_log", bridge.log_path()},
  };
  if (!error.empty()) summary["error"] = error;
  bridge.close();  // reaps SUMO, so its CPU time is counted below
  // Where the time goes: our client versus SUMO (which includes its server work).
  summary["coopsim_cpu_s"] = cpu_s(RUSAGE_SELF);
  summary["sumo_cpu_s"] = cpu_s(RUSAGE_CHILDREN);
  write_summary(a.out, summary);
  std::printf(
      "bridge summary: steps %d, sim time %.1f s, vehicles seen %lld, max concurrent %lld, "
      "collisions %lld, CAVs %lld, %.1f steps/s, TraCI %.2f s (incl. connect), stepping loop %.2f "
      "s%s\n",
      done, bridge.world().sim_time_s, static_cast<long long>(s.vehicles_seen),
      static_cast<long long>(s.max_concurrent), static_cast<long long>(s.collisions),
      static_cast<long long>(s.cavs), wall_s > 0.0 ? done / wall_s : 0.0, s.traci_time_s, wall_s,
      g_stop_signal != 0 ? " (interrupted)" : "");
  std::fflush(stdout);
  if (!error.empty()) throw Error("", error);
}

// `coopsim bridge --domain ID`: the bridge + scorer of a distributed run.
void run_distributed_bridge(BridgeArgs& a) {
  agent::RunConfig& c = a.run;
  c.scenario = a.scenario;
  c.steps = a.steps;
  c.seed = a.seed;
  c.cavs = a.cavs;
  if (!a.out.empty()) c.out_dir = a.out;
  StopSignals signals;
  const nlohmann::json s = agent::run_bridge(c, &g_stop_flag);
  auto num = [&](const char* k, const char* f) {
    return s.contains(k) && s[k].contains(f) && s[k][f].is_number() ? s[k][f].get<double>() : 0.0;
  };
  std::printf(
      "bridge summary: domain %u, steps %d, sim %.1f s, rtf %.3f, AP@0.5 %.3f, AP@0.7 %.3f, "
      "agents not ready %lld, collisions %lld%s\n",
      c.domain_id, s["steps"].get<int>(), s["sim_time_s"].get<double>(),
      s["real_time_factor"].get<double>(), num("ap50", "value"), num("ap70", "value"),
      static_cast<long long>(s["agents_not_ready"].get<std::int64_t>()),
      static_cast<long long>(s["safety"]["collisions"].get<std::int64_t>()),
      s["interrupted"].get<bool>() ? " (interrupted)" : "");
  std::fflush(stdout);
}

void bridge_command(BridgeArgs& a) {
  const bool distributed = a.domain->count() > 0;
  for (const CLI::Option* o : distributed ? a.plain_only : a.domain_only)
    if (o->count() > 0)
      throw UsageError(o->get_name(), distributed ? "is not available with --domain"
                                                  : "needs --domain (the distributed bridge)");
  if (distributed)
    run_distributed_bridge(a);
  else
    run_bridge(a);
}

}  // namespace

void add_bridge_command(CLI::App& app) {
  auto a = std::make_shared<BridgeArgs>();
  auto* sub = app.add_subcommand(
      "bridge",
      "Run SUMO through the TraCI bridge and summarise; with --domain: the bridge + scorer of a "
      "distributed run (agents in `coopsim agent` processes)");
  sub->add_option("scenario", a->scenario, "scenario manifest (.yaml) or SUMO config (.sumocfg)")
      ->required();
  sub->add_option("--steps", a->steps, "steps to run (default: the manifest's duration)");
  sub->add_option("--seed", a->seed, "SUMO --seed (default: the manifest's)");
  sub->add_option("--cavs", a->cavs, "make the first N departing vehicles CAVs");
  sub->add_option("--out", a->out, "output directory (default with --domain: bridge_out)");
  // With --domain the CAVs are handed to the agents anyway (unless --open-loop).
  sub->add_flag("--closed-loop", a->closed_loop, "hand CAVs to coopsim control (setSpeedMode)");
  a->plain_only = {
      sub->add_option("--step-length", a->step_length_s, "step length in s (default: manifest)"),
      sub->add_option("--trace", a->trace, "FCD-like trace file, .csv or .jsonl"),
      sub->add_option("--traci", a->traci, "attach to a running SUMO at HOST:PORT"),
      sub->add_option("--sumo", a->sumo, "sumo binary (default: $COOPSIM_SUMO or sumo on PATH)"),
      sub->add_option("--order", a->order, "TraCI client order for multi-client runs (setOrder)"),
      sub->add_flag("--subscribe-static", a->subscribe_static,
                    "subscribe type and size every step instead of reading them at departure")};

  // Distributed mode (--domain). The perception options must match the agents' (the
  // bridge casts the same lidars for the scorer's visibility rule and records them).
  agent::RunConfig& c = a->run;
  c.out_dir = "bridge_out";
  a->domain = add_dds_options(sub, c);
  const size_t before = sub->get_options().size();
  add_perception_options(sub, c);
  sub->add_option("--agent-processes", c.agent_processes,
                  "--domain: wait for this many `coopsim agent` processes before stepping");
  sub->add_option("--ready-timeout-ms", c.ready_timeout_ms,
                  "--domain: lockstep barrier timeout (a slower agent is reported)")
      ->capture_default_str();
  sub->add_option("--png-frames", c.png_frames, "--domain: BEV pictures to write")
      ->capture_default_str();
  sub->add_flag("--open-loop", c.open_loop, "--domain: keep SUMO's control of the CAVs");
  sub->add_flag("!--no-progress", c.progress, "--domain: no progress line");
  sub->add_option("--db", c.live_db, "--domain: live scoring into this SQLite run store");
  sub->add_option("--http", c.live_http, "--domain: serve the API + dashboard (needs --db)");
  const auto opts = sub->get_options();
  a->domain_only.assign(opts.begin() + static_cast<std::ptrdiff_t>(before), opts.end());
  for (CLI::Option* o : opts)
    if (o->get_name() == "--domain-tag" || o->get_name() == "--dds-interface" ||
        o->get_name() == "--dds-peers")
      a->domain_only.push_back(o);
  sub->callback([a] { bridge_command(*a); });
}

}  // namespace coopsim::cli
