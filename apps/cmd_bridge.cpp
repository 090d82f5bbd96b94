// `coopsim bridge`: run SUMO headless (in-process through libsumo by default, or a
// child / a running SUMO over TraCI), step it, optionally write an FCD-like trace, and
// summarise the run (sim_bridge::run_bridge_only). Needs no model: the light `coopsim`
// runs it without loading libtorch.
//
// With --domain it is the bridge of a distributed run instead (cmd_bridge_domain.cpp,
// in coopsim-torch).
//
// Results are written as they come: the trace is flushed per step, SUMO's log goes to
// <out>/sumo.log, and summary.json is written on every exit path that has a bridge,
// including SIGINT/SIGTERM (the run stops cleanly, then exits 130 / 143) and SUMO failing mid-run
// (the summary records the error, then the command exits 1).
#include <nlohmann/json.hpp>

#include <cstdio>

#include "bridge_command.hpp"
#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "stop_signals.hpp"
#include "sumo_options.hpp"

namespace coopsim::cli {

void run_plain_bridge(BridgeArgs& a) {
  sim_bridge::BridgeOnlyConfig& p = a.plain;
  p.scenario = a.scenario;
  p.steps = a.steps;
  p.seed = a.seed;
  p.cavs = a.cavs;
  p.cav_rate = a.cav_rate;
  p.out_dir = a.out;
  p.closed_loop = a.closed_loop;
  p.sumo = a.sumo;
  const StopSignals signals;
  const nlohmann::json s = sim_bridge::run_bridge_only(p, signals.flag());
  std::printf(
      "bridge summary: %s, steps %d, sim time %.1f s, vehicles seen %lld, max concurrent %lld, "
      "collisions %lld, CAVs %lld, %.1f steps/s, SUMO calls %.2f s, stepping loop %.2f s%s\n",
      s["sumo_transport"].get<std::string>().c_str(), s["steps"].get<int>(),
      s["sim_time_s"].get<double>(), static_cast<long long>(s["vehicles_seen"].get<std::int64_t>()),
      static_cast<long long>(s["max_concurrent"].get<std::int64_t>()),
      static_cast<long long>(s["collisions"].get<std::int64_t>()),
      static_cast<long long>(s["cavs"].get<std::int64_t>()), s["steps_per_s"].get<double>(),
      s["traci_time_s"].get<double>(), s["wall_s"].get<double>(),
      s["interrupted"].get<bool>() ? " (interrupted)" : "");
  std::fflush(stdout);
  signals.throw_if_interrupted(s["interrupted"].get<bool>());  // after the summary
}

CLI::App* add_plain_bridge_command(CLI::App& app, const std::shared_ptr<BridgeArgs>& a) {
  auto* sub = app.add_subcommand(
      "bridge",
      "Run SUMO headless through the bridge and summarise; with --domain ID: the bridge + "
      "scorer of a distributed run (`coopsim bridge --domain 0 --help` lists its options)");
  sub->add_option("scenario", a->scenario, "scenario manifest (.yaml) or SUMO config (.sumocfg)")
      ->required();
  sub->add_option("--steps", a->steps, "steps to run (default: the manifest's duration)");
  sub->add_option("--seed", a->seed, "SUMO --seed (default: the manifest's)");
  sub->add_option("--cavs", a->cavs, "make the first N departing vehicles CAVs");
  sub->add_option("--cav-rate", a->cav_rate, "CAV penetration rate in (0, 1] (seeded by id)");
  sub->add_option("--out", a->out, "output directory (default with --domain: bridge_out)");
  // With --domain the CAVs are handed to the agents anyway (unless --open-loop).
  sub->add_flag("--closed-loop", a->closed_loop, "hand CAVs to coopsim control (setSpeedMode)");
  add_sumo_options(sub, a->sumo);
  a->plain_only = {
      sub->add_option("--step-length", a->plain.step_length_s,
                      "step length in s (default: manifest)"),
      sub->add_option("--trace", a->plain.trace, "FCD-like trace file, .csv or .jsonl"),
      sub->add_option("--order", a->plain.client_order,
                      "TraCI client order for multi-client runs (setOrder; socket)"),
      sub->add_flag("--subscribe-static", a->plain.subscribe_static,
                    "socket: subscribe type and size every step instead of reading them once")};
  sub->callback([a] { run_plain_bridge(*a); });
  return sub;
}

}  // namespace coopsim::cli
