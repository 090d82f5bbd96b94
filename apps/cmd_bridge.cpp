// `coopsim bridge`: run SUMO headless (or attach to one) through our TraCI client,
// step it, optionally write an FCD-like trace, and summarise the run
// (jobs::run_bridge_only).
//
// With --domain it is the bridge of a distributed run instead: jobs::run_bridge (the
// embedded run's loop with the agents in `coopsim agent` processes) publishes the
// world, runs the lockstep barrier, applies the agents' controls and scores their
// perception; it writes what `coopsim run` writes.
//
// Results are written as they come: the trace is flushed per step, SUMO's log goes to
// <out>/sumo.log, and summary.json is written on every exit path that has a bridge,
// including SIGINT/SIGTERM (the run stops cleanly) and SUMO dying mid-run (the
// summary records the error, then the command exits 1).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/jobs/bridge_only.hpp"
#include "coopsim/jobs/run.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace coopsim::cli {

namespace {

struct BridgeArgs {
  std::string scenario, out;
  std::optional<int> steps, cavs;
  std::optional<std::uint64_t> seed;
  bool closed_loop = false;
  jobs::BridgeOnlyConfig plain;  // without --domain
  // --domain: the distributed bridge (RunConfig carries every setting of that mode).
  agent::RunConfig run;
  CLI::Option* domain = nullptr;
  std::vector<CLI::Option*> plain_only, domain_only;  // options of one mode only
};

void run_bridge(const BridgeArgs& a) {
  const StopSignals signals;
  const nlohmann::json s = jobs::run_bridge_only(a.plain, signals.flag());
  std::printf(
      "bridge summary: steps %d, sim time %.1f s, vehicles seen %lld, max concurrent %lld, "
      "collisions %lld, CAVs %lld, %.1f steps/s, TraCI %.2f s (incl. connect), stepping loop %.2f "
      "s%s\n",
      s["steps"].get<int>(), s["sim_time_s"].get<double>(),
      static_cast<long long>(s["vehicles_seen"].get<std::int64_t>()),
      static_cast<long long>(s["max_concurrent"].get<std::int64_t>()),
      static_cast<long long>(s["collisions"].get<std::int64_t>()),
      static_cast<long long>(s["cavs"].get<std::int64_t>()), s["steps_per_s"].get<double>(),
      s["traci_time_s"].get<double>(), s["wall_s"].get<double>(),
      s["interrupted"].get<bool>() ? " (interrupted)" : "");
  std::fflush(stdout);
}

// `coopsim bridge --domain ID`: the bridge + scorer of a distributed run.
void run_distributed_bridge(BridgeArgs& a) {
  agent::RunConfig& c = a.run;
  c.scenario = a.scenario;
  c.steps = a.steps;
  c.seed = a.seed;
  c.cavs = a.cavs;
  if (!a.out.empty()) c.out_dir = a.out;
  const StopSignals signals;
  const nlohmann::json s = jobs::run_bridge(c, signals.flag());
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
  if (distributed) {
    run_distributed_bridge(a);
  } else {
    jobs::BridgeOnlyConfig& p = a.plain;
    p.scenario = a.scenario;
    p.steps = a.steps;
    p.seed = a.seed;
    p.cavs = a.cavs;
    p.out_dir = a.out;
    p.closed_loop = a.closed_loop;
    run_bridge(a);
  }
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
      sub->add_option("--step-length", a->plain.step_length_s,
                      "step length in s (default: manifest)"),
      sub->add_option("--trace", a->plain.trace, "FCD-like trace file, .csv or .jsonl"),
      sub->add_option("--traci", a->plain.traci_address, "attach to a running SUMO at HOST:PORT"),
      sub->add_option("--sumo", a->plain.sumo_binary,
                      "sumo binary (default: $COOPSIM_SUMO or sumo on PATH)"),
      sub->add_option("--order", a->plain.client_order,
                      "TraCI client order for multi-client runs (setOrder)"),
      sub->add_flag("--subscribe-static", a->plain.subscribe_static,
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
