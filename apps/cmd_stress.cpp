// `coopsim stress <scenario> --cavs 1,2,4,...`: one isolated run per CAV count in child
// processes, measured (jobs/stress.hpp); prints the table and writes stress.json,
// stress.md and the cost plot into --out. Exit 1 when a count failed or lost a
// CAV-step (the table says which and why), 2 on bad usage.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/core_model/config.hpp"
#include "coopsim/jobs/stress.hpp"
#include "stop_signals.hpp"

namespace coopsim::cli {

namespace {

struct StressArgs {
  jobs::StressConfig config;
  std::string cavs = "1,2,4,8,16,32,64";
};

void stress_command(StressArgs& a) {
  jobs::StressConfig& c = a.config;
  c.cavs = jobs::parse_cav_counts(a.cavs);
  const StopSignals signals;
  const nlohmann::json r = jobs::run_stress(c, signals.flag());
  std::printf("%s", r["table"].get<std::string>().c_str());
  const nlohmann::json& knee = r["knee"];
  std::printf(
      "knee: %s; real time up to %d CAVs; wrote %s/stress.json, stress.md, "
      "cost_per_agent_step.svg\n",
      knee["cavs"].is_null() ? "none within the sweep" : (knee["cavs"].dump() + " CAVs").c_str(),
      r["real_time_limit_cavs"].get<int>(), c.out_dir.c_str());
  std::fflush(stdout);
  signals.throw_if_interrupted(r["interrupted"].get<bool>());
  if (const int failed = r["failed_counts"].get<int>(); failed > 0)
    throw Error("coopsim stress", std::to_string(failed) +
                                      " CAV count(s) failed or left CAV-steps unscored (see "
                                      "stress.md and each count's logs)");
}

}  // namespace

void add_stress_command(CLI::App& app) {
  auto a = std::make_shared<StressArgs>();
  jobs::StressConfig& c = a->config;
  auto* sub = app.add_subcommand("stress", torch_command_description("stress"));
  sub->add_option("scenario", c.scenario, "scenario manifest listing CAV ids (mode: ids)")
      ->required();
  sub->add_option("--cavs", a->cavs, "CAV counts, ascending, comma separated")
      ->capture_default_str();
  sub->add_option("--steps", c.steps, "steps per run")->capture_default_str();
  sub->add_option("--warmup-steps", c.warmup_steps, "first steps left out of the costs")
      ->capture_default_str();
  sub->add_option("--agent-processes", c.agent_processes,
                  "1: one `coopsim run` process; P > 1: the bridge + P `coopsim agent`s")
      ->capture_default_str();
  sub->add_option("--hosts", c.hosts,
                  "spread the agent processes over this many network namespaces (root)")
      ->capture_default_str();
  sub->add_option("--method", c.method, "fusion method")
      ->check(CLI::IsMember(core_model::method_names()))
      ->capture_default_str();
  sub->add_option("--seed", c.seed, "run seed");
  sub->add_option("--lidar", c.lidar_preset, "lidar preset override (hdl64, vlp32)");
  sub->add_option("--azimuth-steps", c.azimuth_steps, "rays per beam override");
  sub->add_option("--threads", c.threads, "worker threads of a one-process run")
      ->capture_default_str();
  sub->add_option("--domain", c.domain_id, "DDS domain of the runs (each has its own tag)")
      ->capture_default_str();
  sub->add_option("--dds-peers", c.dds_peers,
                  "unicast discovery peers of every run process (turns multicast off)")
      ->delimiter(',');
  sub->add_option("--ready-timeout-ms", c.ready_timeout_ms,
                  "lockstep barrier and partner-message deadline of the runs")
      ->capture_default_str();
  sub->add_option("--run-timeout-s", c.run_timeout_s, "kill a run still going after this")
      ->capture_default_str();
  sub->add_option("--out", c.out_dir, "output directory")->capture_default_str();
  sub->add_flag("!--no-progress", c.progress, "no progress line");
  sub->callback([a] { stress_command(*a); });
}

}  // namespace coopsim::cli
