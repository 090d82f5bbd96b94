#pragma once
// `coopsim stress`: where the agent count breaks real time. For each CAV count one
// isolated run in child processes (`coopsim-torch run`, or with agent_processes > 1 the
// bridge and that many `coopsim agent` processes, optionally spread over network
// namespaces as hosts), measured from outside (process CPU and peak memory from /proc
// and wait4) and from the runs' own files (stage timings, bytes, DDS arrival latency,
// late and unscored CAV-steps). Writes stress.json, stress.md and the cost plot
// (cost_per_agent_step.svg / .png) into out_dir.
#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace coopsim::jobs {

struct StressConfig {
  std::string scenario;  // a manifest whose `cavs` lists ids (mode: ids), enough for max(cavs)
  std::vector<int> cavs = {1, 2, 4, 8, 16, 32, 64};  // ascending, distinct, 1..120
  int steps = 30;  // per run: the 1..64 sweep in about 4 (one process) to 5 minutes on 2 cores
  int warmup_steps = 2;     // first steps left out of the per-step figures (cold caches)
  int agent_processes = 1;  // 1: one `coopsim run` process; P > 1: bridge + P agents
  int hosts = 1;            // > 1: agent processes spread over that many netns "hosts"
  std::string method = "core";
  std::optional<std::uint64_t> seed;
  std::string lidar_preset;            // passed to the runs (e.g. vlp32)
  std::optional<int> azimuth_steps;    // passed to the runs (small lidar for tests)
  int threads = 2;                     // embedded run: workers (<= CAVs); agent procs: 1
  std::uint32_t domain_id = 0;         // DDS domain of the runs (each has its own tag too)
  std::vector<std::string> dds_peers;  // one host: unicast discovery (e.g. 127.0.0.1)
  int run_timeout_s = 900;             // a run still going after this is killed and reported
  int ready_timeout_ms = 20000;        // the lockstep barrier of the runs
  std::string out_dir = "stress_out";
  std::string torch_binary;  // coopsim-torch; empty: next to this executable
  bool progress = true;

  void check() const;  // throws coopsim::UsageError naming the option
};

// "1,2,4" -> {1, 2, 4}. UsageError (naming --cavs) for an empty list, a non-number, a
// count outside 1..120, or a list that is not strictly ascending.
std::vector<int> parse_cav_counts(const std::string& list);

// Runs the sweep; returns what stress.json holds. A run that fails is recorded with its
// error and exit codes and the sweep goes on; Error only when nothing could be measured.
nlohmann::json run_stress(const StressConfig& config, const std::atomic<bool>* stop = nullptr);

}  // namespace coopsim::jobs
