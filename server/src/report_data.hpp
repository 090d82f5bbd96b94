#pragma once
// What a report reads from the store about one run, parsed once.
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "coopsim/server/run_store.hpp"
#include "coopsim/server/svg_plot.hpp"

namespace coopsim::server {

struct RunView {
  RunInfo info;
  nlohmann::json totals, config;
  std::vector<BucketMetrics> buckets;
  std::vector<StepMetrics> steps;  // loaded only for the runs the report is about
  std::string label;               // "run 3 (core)"

  const BucketMetrics* bucket(const std::string& dim, const std::string& label) const;
  std::vector<const BucketMetrics*> dimension(const std::string& dim) const;
  double ap(double threshold) const;  // all/all; 0 when no step
  double kb_per_message() const;
};

RunView load_run_view(const RunStore& store, std::int64_t run_id, bool with_steps = false);

// Numeric x of a bucket label: partners "7+" -> 7, loss "[0.1,0.3)" -> 0.2 (midpoint).
double bucket_x(const std::string& dimension, const std::string& label);

// Writes plots into out_dir; a plot without any point is not drawn but named, with
// why, in not_drawn (report.md lists it).
struct ReportPlotWriter {
  std::string out_dir;
  std::vector<std::string> files, not_drawn;
  void line(const std::string& name, const SvgPlot& plot);
  void bars(const std::string& name, const SvgBarPlot& plot);
};

// The plots of report.hpp, written into out_dir; returns their paths.
std::vector<std::string> write_report_plots(const std::vector<RunView>& runs,
                                            const std::vector<RunView>& scenario_runs,
                                            const std::string& out_dir,
                                            std::vector<std::string>& not_drawn);

// Markdown pieces both reports use.
std::string md_num(double v, int decimals = 3);
std::string md_row(const std::vector<std::string>& cells);
std::string md_header(const std::vector<std::string>& cells);  // row + "| --- | ---: |"
// "## title" and a table with the union of the runs' keys as rows and one column per run
// (labels), "-" where a run lacks the key; "none recorded" when no run has any.
std::string md_keyed_table(const std::string& title, const std::vector<std::string>& labels,
                           const std::vector<std::map<std::string, double>>& per_run, int decimals);

}  // namespace coopsim::server
