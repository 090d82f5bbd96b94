// The stress sweep (jobs/stress.hpp): one isolated run per CAV count, smallest first,
// each measured and written to stress.json as it ends (a later failure keeps the
// earlier counts), with a progress line counting agent-steps (rate and ETA).
#include <spdlog/spdlog.h>

#include <filesystem>

#include "coopsim/common/build_info.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/progress.hpp"
#include "stress_parts.hpp"

namespace coopsim::jobs {

nlohmann::json run_stress(const StressConfig& config, const std::atomic<bool>* stop) {
  config.check();
  const std::vector<std::string> ids =
      stress::scenario_cav_ids(config.scenario, config.cavs.back());
  create_output_dir(config.out_dir);
  const MachineInfo mi = machine_info();
  nlohmann::json result = {
      {"scenario", config.scenario},
      {"method", config.method},
      {"steps", config.steps},
      {"warmup_steps", config.warmup_steps},
      {"agent_processes", config.agent_processes},
      {"hosts", config.hosts},
      {"cavs", config.cavs},
      {"commit", build_commit()},
      {"machine",
       {{"cpu_model", mi.cpu_model}, {"cores", mi.cores}, {"memory_bytes", mi.memory_bytes}}},
      {"counts", nlohmann::json::array()}};
  std::uint64_t total = 0, done = 0;
  for (int n : config.cavs) total += static_cast<std::uint64_t>(n) * config.steps;
  ProgressLine progress("stress", total, "agent-steps");
  int failed = 0;
  for (int n : config.cavs) {
    if (stop && stop->load()) break;
    if (config.progress) progress.update(done, "running " + std::to_string(n) + " CAVs");
    nlohmann::json m;
    try {
      const stress::CountRun run = stress::launch_count(config, n, ids, stop);
      m = stress::measure_count(config, run);
    } catch (const Error& e) {
      m = {{"cavs", n},
           {"error", e.what()},
           {"ok", false},
           {"cav_steps", nlohmann::json::object()},
           {"dds_latency_ms", nlohmann::json::object()},
           {"stage_ms_per_agent_step", nlohmann::json::object()}};
    }
    if (!m.value("ok", false)) {
      ++failed;
      spdlog::warn("stress: {} CAVs: {}", n, m.value("error", std::string("CAV-steps unscored")));
    }
    result["counts"].push_back(m);
    done += static_cast<std::uint64_t>(n) * config.steps;
    char extra[160];
    std::snprintf(extra, sizeof extra, "%d CAVs: rtf %.3f, %.1f CPU ms/agent-step", n,
                  m.value("real_time_factor", 0.0), m.value("cpu_ms_per_agent_step", 0.0));
    if (config.progress) progress.update(done, extra);
    stress::write_stress_report(config, result);
  }
  if (config.progress) progress.finish();
  result["failed_counts"] = failed;
  result["interrupted"] = stop && stop->load();
  result["table"] = stress::write_stress_report(config, result);
  return result;
}

}  // namespace coopsim::jobs
