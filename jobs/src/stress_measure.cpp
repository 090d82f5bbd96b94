// One count's figures (its entry in stress.json) from its processes (CPU, peak memory,
// exit codes: stress_launch.cpp) and the files its run wrote:
//   connectivity.jsonl of the run / bridge: the steps, each with the CAVs not ready;
//   timings.jsonl (the run's, or every agent process's): one line per agent-step with
//     the stage times, the DDS arrival latencies and the partners' messages expected
//     and arrived;
//   perception.jsonl of the run / bridge: the CAV-steps scored, bytes sent;
//   connectivity.jsonl links (the run's, or the agents'): each link's outcome.
// Costs count only the steps after the warm-up ("window"); every CAV-step of the run is
// either scored or counted under cav_steps.unscored_by_reason.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "coopsim/common/error.hpp"
#include "stress_parts.hpp"

namespace coopsim::jobs::stress {

namespace {
using nlohmann::json;
namespace fs = std::filesystem;

std::vector<json> read_lines(const std::string& path) {
  std::vector<json> out;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line))
    if (!line.empty()) out.push_back(json::parse(line, nullptr, false));
  return out;
}

double num_or(const json& j, const char* k) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : 0.0;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(pos);
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

}  // namespace

json measure_count(const StressConfig& cfg, const CountRun& run) {
  json m = {{"cavs", run.cavs},
            {"agent_processes", run.agent_processes},
            {"hosts", cfg.hosts},
            {"dir", run.dir},
            {"wall_total_s", run.wall_total_s},
            {"wall_window_s", run.wall_window_s},
            {"window_steps", run.window_steps}};
  if (!run.error.empty()) m["error"] = run.error;

  // Steps of the run and the window; CAVs not ready per step.
  std::set<long> window, all;
  std::map<long, std::set<std::string>> not_ready;
  {
    const auto steps = read_lines(run.run_dir + "/connectivity.jsonl");
    for (size_t i = 0; i < steps.size(); ++i) {
      if (!steps[i].is_object()) continue;
      const long s = steps[i].value("step", -1L);
      all.insert(s);
      if (static_cast<int>(i) >= cfg.warmup_steps) window.insert(s);
      if (steps[i].contains("not_ready"))
        for (const auto& id : steps[i]["not_ready"]) not_ready[s].insert(id.get<std::string>());
    }
  }

  // Agent-steps: stages, DDS latency, partners' messages; links.
  std::vector<std::string> agent_dirs = run.agent_dirs;
  if (agent_dirs.empty()) agent_dirs.push_back(run.run_dir);
  std::map<std::string, double> stage_sum;
  std::set<std::pair<long, std::string>> computed;  // every step's
  long long window_agent_steps = 0;
  std::vector<double> latency_ms;
  long long expected = 0, arrived = 0;
  std::map<std::string, long long> outcomes;
  for (const std::string& d : agent_dirs) {
    const auto lines = read_lines(d + "/timings.jsonl");
    std::map<long, int> per_step;  // agents of this process per step: the cast's share
    for (const json& t : lines)
      if (t.is_object()) ++per_step[t.value("step", -1L)];
    for (const json& t : lines) {
      if (!t.is_object()) continue;
      const long s = t.value("step", -1L);
      computed.insert({s, t.value("agent", std::string())});
      if (!window.count(s)) continue;
      ++window_agent_steps;
      for (const auto& [k, v] : t.items()) {
        if (!v.is_number() || k == "step" || k.size() < 3 || k.substr(k.size() - 3) != "_ms")
          continue;
        stage_sum[k == "raycast_all_ms" ? "raycast_ms" : k] +=
            k == "raycast_all_ms" ? v.get<double>() / per_step[s] : v.get<double>();
      }
      if (t.contains("dds_latency_ms"))
        for (const auto& v : t["dds_latency_ms"]) latency_ms.push_back(v.get<double>());
      expected += t.value("partner_msgs_expected", 0);
      arrived += t.value("partner_msgs_arrived", 0);
    }
    for (const json& c : read_lines(d + "/connectivity.jsonl"))
      if (c.is_object() && window.count(c.value("step", -1L)) && c.contains("links"))
        for (const auto& l : c["links"]) ++outcomes[l.value("outcome", std::string("?"))];
  }
  const double agent_steps = static_cast<double>(window_agent_steps);
  json stages = json::object();
  double stage_total = 0.0;
  for (const auto& [k, v] : stage_sum) {
    stages[k] = agent_steps > 0 ? v / agent_steps : 0.0;
    if (k != "gather_ms") stage_total += agent_steps > 0 ? v / agent_steps : 0.0;
  }
  m["agent_steps_window"] = window_agent_steps;
  m["stage_ms_per_agent_step"] = stages;
  m["stage_ms_per_agent_step_total_without_gather"] = stage_total;
  m["link_outcomes"] = outcomes;
  m["partner_msgs_expected"] = expected;
  m["partner_msgs_not_arrived"] = expected - arrived;
  m["dds_latency_ms"] = {
      {"samples", latency_ms.size()},
      {"p50", percentile(latency_ms, 0.5)},
      {"p99", percentile(latency_ms, 0.99)},
      {"max", latency_ms.empty() ? 0.0 : *std::max_element(latency_ms.begin(), latency_ms.end())}};

  // CAV-steps scored, and why the others were not.
  std::set<std::pair<long, std::string>> scored;
  double bytes = 0, sent = 0, partners = 0;
  for (const json& p : read_lines(run.run_dir + "/perception.jsonl")) {
    if (!p.is_object() || !all.count(p.value("step", -1L))) continue;
    scored.insert({p["step"].get<long>(), p.value("agent", std::string())});
    partners += p.contains("partners_used") ? static_cast<double>(p["partners_used"].size()) : 0;
    const double b = p.value("bytes_out", 0.0);
    if (b > 0) {
      bytes += b;
      sent += 1;
    }
  }
  json reasons = json::object();
  json unscored = json::array();
  for (const long s : all)
    for (const std::string& id : run.cav_ids) {
      if (scored.count({s, id})) continue;
      const char* why = not_ready[s].count(id) ? "late: not ready within the barrier's deadline"
                        : computed.count({s, id})
                            ? "computed, but its perception did not reach the scorer in time"
                            : "no agent result (not on the road, or its process failed)";
      reasons[why] = reasons.value(why, 0) + 1;
      if (unscored.size() < 50) unscored.push_back({{"step", s}, {"cav", id}, {"reason", why}});
    }
  const long long want =
      static_cast<long long>(cfg.steps) * static_cast<long long>(run.cav_ids.size());
  if (static_cast<int>(all.size()) < cfg.steps)
    reasons["the run ended before this step"] =
        static_cast<long long>(cfg.steps - static_cast<int>(all.size())) *
        static_cast<long long>(run.cav_ids.size());
  m["cav_steps"] = {{"expected", want},
                    {"scored", scored.size()},
                    {"unscored", want - static_cast<long long>(scored.size())},
                    {"unscored_by_reason", reasons},
                    {"unscored_first", unscored}};
  m["bytes_per_message_mean"] = sent > 0 ? bytes / sent : 0.0;
  m["partners_used_mean"] = scored.empty() ? 0.0 : partners / static_cast<double>(scored.size());

  // Processes: CPU of the window per agent-step, peak memory.
  double cpu_window = 0.0, cpu_total = 0.0;
  long peak_max = 0;
  double peak_sum = 0;
  json procs = json::array();
  for (const auto& p : run.processes) {
    cpu_window += p.cpu_window_s;
    cpu_total += p.cpu_total_s;
    peak_max = std::max(peak_max, p.peak_rss_kb);
    peak_sum += static_cast<double>(p.peak_rss_kb);
    procs.push_back({{"role", p.role},
                     {"exit_code", p.exit_code},
                     {"cpu_window_s", p.cpu_window_s},
                     {"cpu_total_s", p.cpu_total_s},
                     {"peak_rss_mb", static_cast<double>(p.peak_rss_kb) / 1024.0},
                     {"log", p.log}});
  }
  m["processes"] = procs;
  m["cpu_window_s"] = cpu_window;
  m["cpu_total_s"] = cpu_total;
  m["peak_rss_mb_max"] = static_cast<double>(peak_max) / 1024.0;
  m["peak_rss_mb_mean"] =
      run.processes.empty() ? 0.0 : peak_sum / 1024.0 / static_cast<double>(run.processes.size());
  m["cpu_ms_per_agent_step"] = agent_steps > 0 ? 1000.0 * cpu_window / agent_steps : 0.0;
  // The agents' share (the bridge's: world, its own lidar cast for the scorer, scoring),
  // and the stage times scaled to it: a stage's ms are its thread's wall time, CPU time
  // only while the threads do not outnumber the cores (8 processes on 2 cores do).
  double cpu_agents = 0.0;
  for (const auto& p : run.processes) cpu_agents += p.role == "bridge" ? 0.0 : p.cpu_window_s;
  const double agents_ms = agent_steps > 0 ? 1000.0 * cpu_agents / agent_steps : 0.0;
  m["cpu_ms_per_agent_step_agents"] = agents_ms;
  m["cpu_ms_per_agent_step_bridge"] = num_or(m, "cpu_ms_per_agent_step") - agents_ms;
  json cpu_stages = json::object();
  for (const auto& [k, v] : stages.items())
    if (k != "gather_ms" && stage_total > 0)
      cpu_stages[k] = v.get<double>() / stage_total * agents_ms;
  m["stage_cpu_ms_per_agent_step"] = cpu_stages;
  m["wall_ms_per_agent_step"] = agent_steps > 0 ? 1000.0 * run.wall_window_s / agent_steps : 0.0;

  // Real time: the window's simulated time over its wall time; the run's own figure
  // (summary.json: start-up of SUMO and the agents' first steps included) next to it.
  const json summary = [&] {
    std::ifstream f(run.run_dir + "/summary.json");
    return f ? json::parse(f, nullptr, false) : json::object();
  }();
  const double step_s = summary.is_object() && summary.value("steps", 0) > 0
                            ? summary.value("sim_time_s", 0.0) / summary.value("steps", 1)
                            : 0.1;
  m["real_time_factor"] = run.wall_window_s > 0
                              ? static_cast<double>(run.window_steps) * step_s / run.wall_window_s
                              : 0.0;
  if (summary.is_object()) {
    m["run_real_time_factor"] = summary.value("real_time_factor", 0.0);
    m["agents_not_ready"] = summary.value("agents_not_ready", 0);
    m["invalid_dropped"] = summary.value("invalid_dropped_total", 0);
    if (summary.contains("error")) m["run_error"] = summary["error"];
  }
  m["ok"] = run.error.empty() && m["cav_steps"]["unscored"].get<long long>() == 0;
  return m;
}

}  // namespace coopsim::jobs::stress
