#include "run_totals.hpp"

#include "coopsim/common/error.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

using nlohmann::json;

Jsonl::Jsonl(const std::filesystem::path& path) : path_(path.string()), f_(path) {
  if (!f_) throw Error(path_, "cannot open for writing");
}

void Jsonl::flush() {
  f_.flush();
  if (!f_) throw Error(path_, "write failed");
}

json drops_json(const comm::DropCounters& d) {
  json j = json::object();
  for (size_t i = 0; i < comm::kDropReasonCount; ++i) {
    const auto r = static_cast<comm::DropReason>(i);
    if (d.get(r)) j[comm::to_string(r)] = d.get(r);
  }
  return j;
}

void RunTotals::add_agent_step(const std::string& agent_id, const AgentStepResult& r) {
  for (const LinkRecord& l : r.links) ++outcomes[comm::to_string(l.outcome)];
  drops[agent_id] = r.drops;  // the agent's counters are cumulative already
  messages_out += r.messages_out;
  bytes_out += r.bytes_out;
  if (r.messages_out) bytes_per_message.add(static_cast<double>(r.bytes_out));
  if (r.sent_ratio > 0) sent_ratio.add(r.sent_ratio);
  partners_used.add(static_cast<double>(r.partners_used.size()));
  thinned += r.thinned ? 1 : 0;
  for (const auto& [stage, ms] : r.timings_ms) stage_ms[stage] += ms;
  ++agent_steps;
}

void RunTotals::add_to_summary(json& summary, int steps_done) const {
  const server::StatsSummary bpm = bytes_per_message.summary();
  // Every (receiver, sender) pair the connectivity model judged, and how many of them
  // it delivered: the share of cooperation the run's traffic allowed.
  std::int64_t links = 0, delivered = 0;
  for (const auto& [outcome, n] : outcomes) {
    links += n;
    if (outcome == comm::to_string(comm::LinkOutcome::delivered)) delivered += n;
  }
  summary["messages"] = {
      {"sent", messages_out},
      {"bytes_sent", bytes_out},
      {"bytes_per_message_mean", bpm.mean},
      {"bytes_per_message_p95", bpm.p95},
      {"sent_ratio_mean", sent_ratio.count() ? sent_ratio.mean() : 0.0},
      {"thinned_to_budget", thinned},
      {"link_outcomes", outcomes},
      {"links", links},
      {"links_delivered_fraction", links ? static_cast<double>(delivered) / links : 0.0},
      {"partners_used_mean", partners_used.count() ? partners_used.mean() : 0.0}};
  comm::DropCounters all;
  for (const auto& [id, d] : drops)
    for (size_t i = 0; i < comm::kDropReasonCount; ++i) {
      const auto r = static_cast<comm::DropReason>(i);
      for (uint64_t k = 0; k < d.get(r); ++k) all.add(r);
    }
  summary["invalid_dropped"] = drops_json(all);
  summary["invalid_dropped_total"] = all.total();
  summary["agents_not_ready"] = late_ready;
  json stages = json::object();
  for (const auto& [stage, ms] : stage_ms) stages[stage] = agent_steps ? ms / agent_steps : 0.0;
  summary["mean_agent_stage_ms"] = stages;
  summary["mean_raycast_all_ms"] = steps_done ? raycast_ms / steps_done : 0.0;
  summary["mean_step_ms"] = steps_done ? step_ms / steps_done : 0.0;
  json phases = json::object();
  for (const auto& [phase, ms] : phase_ms) phases[phase] = steps_done ? ms / steps_done : 0.0;
  summary["mean_step_phase_ms"] = phases;
}

}  // namespace coopsim::jobs
