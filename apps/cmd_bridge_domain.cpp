// `coopsim bridge --domain ID`: the bridge of a distributed run (coopsim-torch only).
// jobs::run_bridge (the embedded run's loop with the agents in `coopsim agent`
// processes) publishes the world, runs the lockstep barrier, applies the agents'
// controls and scores their perception; it writes what `coopsim run` writes. Without
// --domain the same command is the plain bridge (cmd_bridge.cpp).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "bridge_command.hpp"
#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/jobs/run.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace coopsim::cli {

namespace {

struct DomainArgs {
  agent::RunConfig run;  // every setting of the distributed mode
  CLI::Option* domain = nullptr;
  std::vector<CLI::Option*> domain_only;
};

void run_distributed_bridge(const BridgeArgs& a, DomainArgs& d) {
  agent::RunConfig& c = d.run;
  c.scenario = a.scenario;
  c.steps = a.steps;
  c.seed = a.seed;
  c.cavs = a.cavs;
  c.cav_rate = a.cav_rate;
  c.sumo = a.sumo;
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
  signals.throw_if_interrupted(s["interrupted"].get<bool>());  // after the summary
}

void bridge_command(BridgeArgs& a, DomainArgs& d) {
  const bool distributed = d.domain->count() > 0;
  for (const CLI::Option* o : distributed ? a.plain_only : d.domain_only)
    if (o->count() > 0)
      throw UsageError(o->get_name(), distributed ? "is not available with --domain"
                                                  : "needs --domain (the distributed bridge)");
  if (distributed) {
    run_distributed_bridge(a, d);
  } else {
    run_plain_bridge(a);
  }
}

}  // namespace

void add_bridge_command(CLI::App& app) {
  auto a = std::make_shared<BridgeArgs>();
  auto d = std::make_shared<DomainArgs>();
  CLI::App* sub = add_plain_bridge_command(app, a);

  // Distributed mode (--domain). The perception options must match the agents' (the
  // bridge casts the same lidars for the scorer's visibility rule and records them).
  agent::RunConfig& c = d->run;
  c.out_dir = "bridge_out";
  d->domain = add_dds_options(sub, c);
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
  d->domain_only.assign(opts.begin() + static_cast<std::ptrdiff_t>(before), opts.end());
  for (CLI::Option* o : opts)
    if (o->get_name() == "--domain-tag" || o->get_name() == "--dds-interface" ||
        o->get_name() == "--dds-peers")
      d->domain_only.push_back(o);
  sub->callback([a, d] { bridge_command(*a, *d); });
}

}  // namespace coopsim::cli
