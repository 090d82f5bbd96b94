// The report's PNG plots (report.hpp lists them), drawn with plot.hpp.
#include <algorithm>
#include <map>

#include "coopsim/common/image.hpp"
#include "coopsim/server/plot.hpp"
#include "report_data.hpp"

namespace coopsim::server {

namespace {

// AP@0.5 over one bucket dimension, one series per run (buckets without GT left out).
LinePlot ap_over(const std::vector<RunView>& runs, const std::string& dim, const std::string& title,
                 const std::string& x_label) {
  LinePlot p{title, x_label, "AP@0.5", {}, true};
  for (const RunView& r : runs) {
    LineSeries s{r.label, {}, {}};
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

}  // namespace

std::vector<std::string> write_report_plots(const std::vector<RunView>& runs,
                                            const std::vector<RunView>& scenario_runs,
                                            const std::string& out_dir) {
  std::vector<std::string> files;
  auto save = [&](const std::string& name, const Image& img) {
    files.push_back(out_dir + "/" + name);
    write_png(files.back(), img);
  };

  // AP vs bytes per message over the scenario's runs, sorted by bytes.
  std::vector<const RunView*> by_bytes;
  for (const RunView& r : scenario_runs)
    if (r.info.steps > 0) by_bytes.push_back(&r);
  std::sort(by_bytes.begin(), by_bytes.end(), [](const RunView* a, const RunView* b) {
    return a->kb_per_message() < b->kb_per_message();
  });
  LinePlot bytes{"AP VS BYTES PER MESSAGE", "KB per message", "AP", {}, true};
  bytes.series = {{"AP@0.5", {}, {}}, {"AP@0.7", {}, {}}};
  for (const RunView* r : by_bytes) {
    for (int k = 0; k < 2; ++k) bytes.series[k].x.push_back(r->kb_per_message());
    bytes.series[0].y.push_back(r->ap(0.5));
    bytes.series[1].y.push_back(r->ap(0.7));
  }
  save("ap_vs_bytes.png", render_line_plot(bytes));
  save("ap_vs_loss.png",
       render_line_plot(ap_over(runs, "loss", "AP VS LOSS RATE", "observed loss rate")));
  save("ap_vs_partners.png",
       render_line_plot(ap_over(runs, "partners", "AP VS PARTNERS", "partners heard")));

  // Safety per method: the newest run of each method in the scenario (ids grow).
  std::map<std::string, const RunView*> newest;
  for (const RunView& r : scenario_runs) {
    auto& slot = newest[r.info.method];
    if (!slot || r.info.id > slot->info.id) slot = &r;
  }
  BarPlot safety{"SAFETY PER METHOD", "count", {}, {"collisions", "hard brakes"}, {{}, {}}};
  for (const auto& [method, r] : newest) {
    safety.groups.push_back(method);
    safety.values[0].push_back(r->totals.value("collisions", 0));
    safety.values[1].push_back(r->totals.value("hard_brakes", 0));
  }
  save("safety.png", render_bar_plot(safety));

  // Timing breakdown: union of the stages of the runs, one bar per run.
  BarPlot timing{"TIMING BREAKDOWN", "mean ms per step", {}, {}, {}};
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
  save("timing.png", render_bar_plot(timing));
  return files;
}

}  // namespace coopsim::server
