#pragma once
// What a run accumulates over its steps for summary.json (messages, bytes, link
// outcomes, invalid samples dropped, per-stage timings), and the per-step jsonl files.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "coopsim/agent/agent_runtime.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/server/comm_stats.hpp"

namespace coopsim::jobs {

// A jsonl file flushed per step: whatever happens later, written lines stay.
class Jsonl {
 public:
  explicit Jsonl(const std::filesystem::path& path);
  void write(const nlohmann::json& j) { f_ << j.dump() << '\n'; }
  void flush();

 private:
  std::string path_;
  std::ofstream f_;
};

// {reason: count} of the non-zero counters.
nlohmann::json drops_json(const comm::DropCounters& d);

struct RunTotals {
  std::uint64_t messages_out = 0, bytes_out = 0, thinned = 0, late_ready = 0;
  std::map<std::string, std::uint64_t> outcomes;  // link outcome -> count
  std::map<std::string, double> stage_ms;         // summed over agent-steps
  std::uint64_t agent_steps = 0;
  double raycast_ms = 0, step_ms = 0;  // summed over steps
  // The step's phases, summed over steps: sumo (the TraCI / libsumo step), world (to
  // DDS), agents (every CAV's lidar and model, raycast included), barrier (waiting for
  // readys, applying controls), collect (perception from DDS), score, logs. They add up
  // to step_ms, so a slow step says where its time went.
  std::map<std::string, double> phase_ms;
  server::StreamingStats bytes_per_message, sent_ratio, partners_used;
  std::map<std::string, comm::DropCounters> drops;  // per agent, cumulative

  void add_agent_step(const std::string& agent_id, const agent::AgentStepResult& r);
  // messages, invalid_dropped(_total), agents_not_ready and the mean timings.
  void add_to_summary(nlohmann::json& summary, int steps_done) const;
};

}  // namespace coopsim::jobs
