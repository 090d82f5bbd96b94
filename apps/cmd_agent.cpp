// `coopsim agent`: CAV agents of a distributed run in this process (the bridge and
// scorer is `coopsim bridge --domain` on the same domain). Parsing and wiring
// only: agent/agent_process.hpp does it. SIGINT/SIGTERM stop after the current step
// (exit 130 / 143 after the summary).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "coopsim/agent/agent_process.hpp"
#include "default_weights.hpp"
#include "run_options.hpp"
#include "stop_signals.hpp"

namespace coopsim::cli {

namespace {

struct AgentArgs {
  agent::RunConfig config;
  std::string cavs;  // comma separated
};

void agent_command(AgentArgs& a) {
  a.config.weights = resolve_weights(a.config.weights, a.config.method);
  std::stringstream ss(a.cavs);
  for (std::string id; std::getline(ss, id, ',');)
    if (!id.empty()) a.config.hosted_cavs.push_back(id);
  const StopSignals signals;
  const nlohmann::json s = agent::run_agent_process(a.config, signals.flag());
  std::printf("agent summary: cavs %s, steps %d, messages sent %llu%s\n", a.cavs.c_str(),
              s["steps"].get<int>(),
              static_cast<unsigned long long>(s["messages_sent"].get<std::uint64_t>()),
              s["interrupted"].get<bool>() ? " (interrupted)" : "");
  std::fflush(stdout);
  signals.throw_if_interrupted(s["interrupted"].get<bool>());  // after the summary
}

}  // namespace

void add_agent_command(CLI::App& app) {
  auto a = std::make_shared<AgentArgs>();
  agent::RunConfig& c = a->config;
  c.out_dir = "agent_out";
  auto* sub = app.add_subcommand("agent", torch_command_description("agent"));
  sub->add_option("scenario", c.scenario, "scenario manifest (.yaml) or .sumocfg")->required();
  sub->add_option("--cavs", a->cavs, "CAV ids this process runs, comma separated")->required();
  add_perception_options(sub, c);
  add_dds_options(sub, c);
  sub->add_option("--steps", c.steps, "stop after this many worlds");
  sub->add_option("--seed", c.seed, "run seed (as given to the bridge)");
  sub->add_option("--out", c.out_dir, "output directory")->capture_default_str();
  sub->add_option("--weights", c.weights,
                  "checkpoint (default: weights/<method>.pt if shipped; \"random\": untrained)");
  sub->add_option("--threads", c.threads, "worker threads")->capture_default_str();
  sub->add_option("--gather-timeout-ms", c.gather_timeout_ms, "wait for partners' messages")
      ->capture_default_str();
  sub->add_option("--idle-timeout-s", c.idle_timeout_s, "stop after no world for this long")
      ->capture_default_str();
  sub->callback([a] { agent_command(*a); });
}

}  // namespace coopsim::cli
