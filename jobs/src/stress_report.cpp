// What a stress sweep writes: stress.json (every count's entry, the knee, the flatness
// check), stress.md and the printed table (the same rows), and the cost plot
// cost_per_agent_step.svg (log x) / .png.
//
// The knee: the smallest count from which every count's CPU cost per agent-step is over
// 1.2 x the lowest cost of the smaller counts (none: no lasting rise over 20%). Next to it the
// real-time limit: the largest count still at real-time factor >= 1 on this machine.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/server/plot.hpp"
#include "coopsim/server/svg_plot.hpp"
#include "stress_parts.hpp"

namespace coopsim::jobs::stress {

namespace {
using nlohmann::json;

double num(const json& j, const char* k) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : 0.0;
}
// A stage's CPU ms per agent-step: its thread time scaled to the agents' measured CPU.
double stage(const json& c, const char* k) {
  return c.contains("stage_cpu_ms_per_agent_step") ? num(c["stage_cpu_ms_per_agent_step"], k) : 0.0;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

json knee_of(const json& counts) {
  const char* rule =
      "the smallest count from which every count costs over 1.2 x the lowest cost of the "
      "counts below it (one noisy count does not make a knee)";
  std::vector<std::pair<int, double>> v;  // (cavs, CPU ms per agent-step) of measured counts
  for (const json& c : counts)
    if (c.value("agent_steps_window", 0) > 0)
      v.emplace_back(c["cavs"].get<int>(), num(c, "cpu_ms_per_agent_step"));
  for (size_t k = 1; k < v.size(); ++k) {
    double lowest = v[0].second;
    for (size_t i = 0; i < k; ++i) lowest = std::min(lowest, v[i].second);
    bool all_above = true;
    for (size_t j = k; j < v.size(); ++j) all_above = all_above && v[j].second > 1.2 * lowest;
    if (all_above)
      return {{"cavs", v[k].first},
              {"cpu_ms_per_agent_step", v[k].second},
              {"lowest_before_ms", lowest},
              {"rule", rule}};
  }
  return {{"cavs", nullptr}, {"rule", rule}};
}

// Cost per agent-step from 4 CAVs up: spread against the mean (the issue's +-20%).
json flatness_of(const json& counts) {
  std::vector<double> v;
  for (const json& c : counts)
    if (c["cavs"].get<int>() >= 4 && c.value("agent_steps_window", 0) > 0)
      v.push_back(num(c, "cpu_ms_per_agent_step"));
  if (v.size() < 2) return {{"counts", v.size()}};
  double mean = 0;
  for (double x : v) mean += x / static_cast<double>(v.size());
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  return {{"counts", v.size()},
          {"mean_ms", mean},
          {"min_ms", *lo},
          {"max_ms", *hi},
          {"max_deviation", std::max(mean - *lo, *hi - mean) / mean},
          {"within_20_percent", std::max(mean - *lo, *hi - mean) <= 0.2 * mean}};
}

std::string table_of(const json& counts) {
  std::ostringstream t;
  t << "| CAVs | agent procs | RTF | CPU ms / agent-step | of it bridge | wall ms / agent-step | "
       "raycast | "
       "bev | encode | compress | warp | fuse | heads | gather (wait) | partners | KB/msg | "
       "DDS p50 / p99 ms | peak MB (max) | CAV-steps unscored | not ready | msgs not arrived |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const json& c : counts) {
    const json& lat = c["dds_latency_ms"];
    t << "| " << c["cavs"].get<int>() << " | " << std::max(1, c.value("agent_processes", 0))
      << " | " << fmt("%.3f", num(c, "real_time_factor")) << " | "
      << fmt("%.1f", num(c, "cpu_ms_per_agent_step")) << " | "
      << fmt("%.1f", num(c, "cpu_ms_per_agent_step_bridge")) << " | "
      << fmt("%.1f", num(c, "wall_ms_per_agent_step")) << " | "
      << fmt("%.1f", stage(c, "raycast_ms")) << " | " << fmt("%.1f", stage(c, "bev_ms")) << " | "
      << fmt("%.1f", stage(c, "encode_ms")) << " | " << fmt("%.1f", stage(c, "compress_ms"))
      << " | " << fmt("%.1f", stage(c, "decompress_warp_ms")) << " | "
      << fmt("%.1f", stage(c, "fuse_ms")) << " | " << fmt("%.1f", stage(c, "heads_ms")) << " | "
      << fmt("%.1f", num(c["stage_ms_per_agent_step"], "gather_ms")) << " | "
      << fmt("%.2f", num(c, "partners_used_mean")) << " | "
      << fmt("%.1f", num(c, "bytes_per_message_mean") / 1000.0) << " | "
      << (num(lat, "samples") > 0
              ? fmt("%.2f", num(lat, "p50")) + " / " + fmt("%.2f", num(lat, "p99"))
              : std::string("-"))
      << " | " << fmt("%.0f", num(c, "peak_rss_mb_max")) << " | "
      << static_cast<long long>(num(c["cav_steps"], "unscored")) << " of "
      << static_cast<long long>(num(c["cav_steps"], "expected")) << " | "
      << static_cast<long long>(num(c, "agents_not_ready")) << " | "
      << static_cast<long long>(num(c, "partner_msgs_not_arrived")) << " |";
    if (c.contains("error")) t << " error: " << c["error"].get<std::string>();
    t << "\n";
  }
  return t.str();
}

void write_plots(const std::string& dir, const json& counts, const json& knee) {
  std::vector<double> x, cpu, wall;
  for (const json& c : counts)
    if (c.value("agent_steps_window", 0) > 0) {
      x.push_back(c["cavs"].get<double>());
      cpu.push_back(num(c, "cpu_ms_per_agent_step"));
      wall.push_back(num(c, "wall_ms_per_agent_step"));
    }
  if (x.empty()) return;
  const std::string knee_text = knee["cavs"].is_null() ? "no knee (no lasting rise over 20%)"
                                                       : "knee at " + knee["cavs"].dump() + " CAVs";
  server::SvgPlot p;
  p.title = "Cost per agent-step against CAV count (" + knee_text + ")";
  p.x_label = "CAVs (log scale)";
  p.y_label = "ms per agent-step";
  p.log_x = true;
  server::SvgSeries s1, s2;
  s1.name = "CPU ms (all processes)";
  s1.x = x;
  s1.y = cpu;
  s2.name = "wall ms (on this machine's cores)";
  s2.x = x;
  s2.y = wall;
  p.series = {s1, s2};
  server::write_svg_plot(dir + "/cost_per_agent_step.svg", p);
  server::LinePlot lp;
  lp.title = "COST PER AGENT-STEP, " + knee_text;
  lp.x_label = "LOG2 CAVS";
  lp.y_label = "MS";
  std::vector<double> lx;
  for (double v : x) lx.push_back(std::log2(v));
  server::LineSeries l1, l2;
  l1.name = "CPU MS";
  l1.x = lx;
  l1.y = cpu;
  l2.name = "WALL MS";
  l2.x = lx;
  l2.y = wall;
  lp.series = {l1, l2};
  write_png(dir + "/cost_per_agent_step.png", server::render_line_plot(lp));
}

}  // namespace

std::string write_stress_report(const StressConfig& cfg, json& result) {
  const json& counts = result["counts"];
  result["knee"] = knee_of(counts);
  result["cost_4_and_up"] = flatness_of(counts);
  int rt_limit = 0;
  for (const json& c : counts)
    if (num(c, "real_time_factor") >= 1.0) rt_limit = std::max(rt_limit, c["cavs"].get<int>());
  result["real_time_limit_cavs"] = rt_limit;
  write_file_atomic(cfg.out_dir + "/stress.json", result.dump(2) + "\n");
  const std::string table = table_of(counts);
  std::ostringstream md;
  md << "# coopsim stress: " << result["scenario"].get<std::string>() << ", method " << cfg.method
     << ", " << cfg.steps << " steps (" << cfg.warmup_steps << " warm-up left out), "
     << (cfg.agent_processes > 1 ? std::to_string(cfg.agent_processes) + " agent processes"
                                 : std::string("one process"))
     << (cfg.hosts > 1 ? " on " + std::to_string(cfg.hosts) + " netns hosts" : std::string())
     << "\n\nMachine: " << result["machine"]["cpu_model"].get<std::string>() << ", "
     << result["machine"]["cores"].get<int>() << " cores; commit "
     << result["commit"].get<std::string>() << ".\n\n"
     << table << "\nKnee: "
     << (result["knee"]["cavs"].is_null() ? std::string("none (no lasting rise over 20%)")
                                          : result["knee"]["cavs"].dump() + " CAVs")
     << " (" << result["knee"]["rule"].get<std::string>() << "). Real time (RTF >= 1) up to "
     << rt_limit << " CAVs.";
  if (result["cost_4_and_up"].contains("max_deviation"))
    md << " Cost per agent-step from 4 CAVs up: mean "
       << fmt("%.1f", num(result["cost_4_and_up"], "mean_ms")) << " ms, largest deviation "
       << fmt("%.0f", 100 * num(result["cost_4_and_up"], "max_deviation")) << "%.";
  md << "\n\nCPU ms / agent-step: the CPU time of every process of the run (/proc) over the steps "
        "after the warm-up, divided by the agent-steps done in them; \"of it bridge\": the "
        "bridge's part (world, its own lidar cast for the scorer, scoring). Stage columns "
        "(raycast .. heads): the agents' CPU split by each stage's share of their thread "
        "time (raycast: the shared cast divided among a process's agents; "
        "stage_ms_per_agent_step in stress.json has the raw thread ms, which time-slicing "
        "inflates when processes outnumber cores); gather (wait) is raw thread ms waiting "
        "for partners' messages, not work. DDS p50 / p99: a feature sample's arrival at a "
        "reader minus its source timestamp.\n";
  write_file_atomic(cfg.out_dir + "/stress.md", md.str());
  write_plots(cfg.out_dir, counts, result["knee"]);
  return table;
}

}  // namespace coopsim::jobs::stress
