// `coopsim agent`: CAV agents of a distributed run in this process (the bridge and
// scorer is `coopsim bridge --domain` on the same domain). Parsing and wiring
// only: agent/run.hpp does it. SIGINT/SIGTERM stop after the current step.
#include <nlohmann/json.hpp>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>
#include <sstream>

#include "commands.hpp"
#include "coopsim/agent/run.hpp"
#include "default_weights.hpp"
#include "run_options.hpp"

namespace coopsim::cli {

namespace {

std::atomic<bool> g_agent_stop{false};

extern "C" void on_agent_stop(int) {
  g_agent_stop.store(true);
}

struct AgentArgs {
  agent::RunConfig config;
  std::string cavs;  // comma separated
};

void agent_command(AgentArgs& a) {
  a.config.weights = resolve_weights(a.config.weights, a.config.method);
  std::stringstream ss(a.cavs);
  for (std::string id; std::getline(ss, id, ',');)
    if (!id.empty()) a.config.hosted_cavs.push_back(id);
  struct sigaction sa {
  }, old_int{}, old_term{};
  sa.sa_handler = on_agent_stop;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  nlohmann::json s;
  try {
    s = agent::run_agent_process(a.config, &g_agent_stop);
  } catch (...) {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
    throw;
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  std::printf("agent summary: cavs %s, steps %d, messages sent %llu%s\n", a.cavs.c_str(),
              s["steps"].get<int>(),
              static_cast<unsigned long long>(s["messages_sent"].get<std::uint64_t>()),
              s["interrupted"].get<bool>() ? " (interrupted)" : "");
  std::fflush(stdout);
}

}  // namespace

void add_agent_command(CLI::App& app) {
  auto a = std::make_shared<AgentArgs>();
  agent::RunConfig& c = a->config;
  c.out_dir = "agent_out";
  auto* sub = app.add_subcommand("agent", "CAV agents of a distributed run (one DDS domain)");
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
  sub->add_option("--gather-timeout-ms", c.gather_timeout_ms, "wait for partners' messages");
  sub->add_option("--idle-timeout-s", c.idle_timeout_s, "stop after no world for this long");
  sub->callback([a] { agent_command(*a); });
}

}  // namespace coopsim::cli
