// The report's SVG plots of stored runs (report.hpp lists them), drawn with svg_plot.hpp.
#include <algorithm>
#include <map>

#include "coopsim/server/svg_plot.hpp"
#include "report_data.hpp"

namespace coopsim::server {

namespace {

// AP@0.5 over one bucket dimension, one series per run (buckets without GT left out).
SvgPlot ap_over(const std::vector<RunView>& runs, const std::string& dim, const std::string& title,
                const std::string& x_label) {
  SvgPlot p;
  p.title = title, p.x_label = x_label, p.y_label = "AP@0.5";
  for (const RunView& r : runs) {
    SvgSeries s;
    s.name = r.label;
    for (const BucketMetrics* b : r.dimension(dim)) {
      if (!b->ap50_defined) continue;
      const double x = bucket_x(dim, b->key.label);
      if (x < 0) continue;  // "none": no partner, no loss/distance to place
      s.x.push_back(x);
      s.y.push_back(b->ap50);
    }
    p.series.push_back(s);
  }
  return p;
}

// One curve per run of a per-step column of the store.
template <typename F>
SvgPlot over_steps(const std::vector<RunView>& runs, const std::string& title,
                   const std::string& y_label, F value) {
  SvgPlot p;
  p.title = title, p.x_label = "step", p.y_label = y_label;
  for (const RunView& r : runs) {
    SvgSeries s;
    s.name = r.label, s.markers = false;
    for (const StepMetrics& m : r.steps) {
      s.x.push_back(static_cast<double>(m.step));
      s.y.push_back(value(m));
    }
    p.series.push_back(s);
  }
  return p;
}

}  // namespace

std::vector<std::string> write_report_plots(const std::vector<RunView>& runs,
                                            const std::vector<RunView>& scenario_runs,
                                            const std::string& out_dir,
                                            std::vector<std::string>& not_drawn) {
  ReportPlotWriter w{out_dir, {}, {}};

  // AP vs bytes per message over the scenario's runs, each point named by its run.
  SvgPlot bytes;
  bytes.title = "AP vs bytes per message (runs of the scenario)";
  bytes.x_label = "KB per message", bytes.y_label = "AP";
  bytes.series.resize(2);
  bytes.series[0].name = "AP@0.5";
  bytes.series[1].name = "AP@0.7";
  for (const RunView& r : scenario_runs) {
    if (r.info.steps == 0) continue;
    for (int k = 0; k < 2; ++k) {
      bytes.series[k].x.push_back(r.kb_per_message());
      bytes.series[k].y.push_back(r.ap(k == 0 ? 0.5 : 0.7));
      bytes.series[k].point_labels.push_back(k == 0 ? "run " + std::to_string(r.info.id) : "");
    }
  }
  w.line("ap_vs_bytes.svg", bytes);
  w.line("ap_vs_loss.svg", ap_over(runs, "loss", "AP vs observed loss rate", "observed loss rate"));
  w.line("ap_vs_partners.svg", ap_over(runs, "partners", "AP vs partners heard", "partners heard"));
  w.line("ap_over_steps.svg", over_steps(runs, "AP@0.5 so far, over steps", "AP@0.5 (cumulative)",
                                         [](const StepMetrics& m) { return m.ap50; }));
  w.line("kb_over_steps.svg", over_steps(runs, "Bytes per message over steps", "KB per message",
                                         [](const StepMetrics& m) { return m.kb_per_message; }));
  w.line("rtf_over_steps.svg", over_steps(runs, "Real-time factor over steps", "real-time factor",
                                          [](const StepMetrics& m) { return m.rtf; }));

  // Safety per method: the newest run of each method in the scenario (ids grow).
  std::map<std::string, const RunView*> newest;
  for (const RunView& r : scenario_runs) {
    auto& slot = newest[r.info.method];
    if (!slot || r.info.id > slot->info.id) slot = &r;
  }
  SvgBarPlot safety;
  safety.title = "Safety per method (newest run of each)";
  safety.y_label = "count", safety.series = {"collisions", "hard brakes"}, safety.values = {{}, {}};
  for (const auto& [method, r] : newest) {
    safety.groups.push_back(method);
    safety.values[0].push_back(r->totals.value("collisions", 0));
    safety.values[1].push_back(r->totals.value("hard_brakes", 0));
  }
  w.bars("safety.svg", safety);

  // Timing breakdown: union of the stages of the runs, one bar per run.
  SvgBarPlot timing;
  timing.title = "Timing breakdown", timing.y_label = "mean ms per step";
  std::map<std::string, int> stages;
  for (const RunView& r : runs) {
    const nlohmann::json t = r.totals.value("timing_mean_ms", nlohmann::json::object());
    for (const auto& [stage, ms] : t.items()) stages.emplace(stage, 0);
  }
  for (const auto& [stage, unused] : stages) timing.groups.push_back(stage);
  for (const RunView& r : runs) {
    timing.series.push_back(r.label);
    std::vector<double> row;
    const auto t = r.totals.value("timing_mean_ms", nlohmann::json::object());
    for (const auto& stage : timing.groups) row.push_back(t.value(stage, 0.0));
    timing.values.push_back(row);
  }
  w.bars("timing.svg", timing);
  not_drawn = w.not_drawn;
  return w.files;
}

void ReportPlotWriter::line(const std::string& name, const SvgPlot& p) {
  for (const SvgSeries& s : p.series)
    if (!s.x.empty()) {
      files.push_back(out_dir + "/" + name);
      write_svg_plot(files.back(), p);
      return;
    }
  not_drawn.push_back(name + " (no data: " + p.title + ")");
}

void ReportPlotWriter::bars(const std::string& name, const SvgBarPlot& p) {
  if (p.groups.empty()) {
    not_drawn.push_back(name + " (no data: " + p.title + ")");
    return;
  }
  files.push_back(out_dir + "/" + name);
  write_svg_bar_plot(files.back(), p);
}

}  // namespace coopsim::server
