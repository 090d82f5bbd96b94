// report.md: a run (and optionally a comparison run) side by side, from the store.
#include "coopsim/server/report.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/server/machine_json.hpp"
#include "report_data.hpp"

namespace coopsim::server {

namespace {

std::string num(double v, int decimals = 3) {
  return md_num(v, decimals);
}

std::string opt_num(bool defined, double v) {
  return defined ? num(v) : "n/a";
}

std::string row(const std::vector<std::string>& cells) {
  return md_row(cells);
}

std::string header(const std::vector<std::string>& cells) {
  return md_header(cells);
}

std::string totals_num(const RunView& r, const char* key, int decimals) {
  const auto& v = r.totals.contains(key) ? r.totals[key] : nlohmann::json();
  return v.is_number() ? num(v.get<double>(), decimals) : "n/a";
}

void summary(std::ostringstream& md, const std::vector<RunView>& runs) {
  std::vector<std::string> h{""};
  for (const auto& r : runs) h.push_back(r.label);
  md << header(h);
  auto line = [&](const std::string& name, auto cell) {
    std::vector<std::string> c{name};
    for (const auto& r : runs) c.push_back(cell(r));
    md << row(c);
  };
  line("scenario", [](const RunView& r) { return r.info.scenario; });
  line("method", [](const RunView& r) { return r.info.method; });
  line("config", [](const RunView& r) { return "`" + r.config.dump() + "`"; });
  line("git commit", [](const RunView& r) { return r.info.git_commit; });
  line("machine", [](const RunView& r) {
    const std::string m = machine_summary(r.info.machine_json);
    return m.empty() ? std::string("not recorded") : m;
  });
  line("status", [](const RunView& r) { return r.info.status; });
  line("started / ended",
       [](const RunView& r) { return r.info.started_at + " / " + r.info.ended_at; });
  line("steps", [](const RunView& r) { return std::to_string(r.info.steps); });
  auto all = [](const RunView& r) { return r.bucket("all", "all"); };
  line("AP@0.5", [&](const RunView& r) {
    auto b = all(r);
    return b ? opt_num(b->ap50_defined, b->ap50) : "n/a";
  });
  line("AP@0.7", [&](const RunView& r) {
    auto b = all(r);
    return b ? opt_num(b->ap70_defined, b->ap70) : "n/a";
  });
  line("IoU vehicle / road / lane", [&](const RunView& r) {
    auto b = all(r);
    return b ? num(b->iou_vehicle) + " / " + num(b->iou_road) + " / " + num(b->iou_lane) : "n/a";
  });
  line("messages", [](const RunView& r) { return totals_num(r, "messages", 0); });
  line("bytes per message (mean / p95)", [](const RunView& r) {
    return totals_num(r, "bytes_per_message_mean", 1) + " / " +
           totals_num(r, "bytes_per_message_p95", 1);
  });
  line("partners heard (mean)", [](const RunView& r) { return totals_num(r, "partners_mean", 2); });
  line("real-time factor (mean)", [](const RunView& r) { return totals_num(r, "rtf_mean", 2); });
  line("collisions", [](const RunView& r) { return totals_num(r, "collisions", 0); });
  line("hard brakes", [](const RunView& r) { return totals_num(r, "hard_brakes", 0); });
  line("min TTC (s)", [](const RunView& r) { return totals_num(r, "min_ttc_s", 2); });
}

// One table per totals map (drops, links, timings): keys as rows, runs as columns.
void keyed(std::ostringstream& md, const std::vector<RunView>& runs, const char* key,
           const std::string& title, int decimals) {
  std::vector<std::string> labels;
  std::vector<std::map<std::string, double>> per_run;
  for (const auto& r : runs) {
    labels.push_back(r.label);
    auto& m = per_run.emplace_back();
    const nlohmann::json t = r.totals.value(key, nlohmann::json::object());
    for (const auto& [k, v] : t.items())
      if (v.is_number()) m[k] = v.get<double>();
  }
  md << md_keyed_table(title, labels, per_run, decimals);
}

void buckets(std::ostringstream& md, const std::vector<RunView>& runs) {
  md << "\n## Per connectivity condition\n\nAP@0.5 / AP@0.7 (CAV-steps) per run.\n";
  for (const char* dim : {"partners", "loss", "latency", "distance", "outage"}) {
    std::map<std::string, double> labels;  // label -> x for ordering
    for (const auto& r : runs)
      for (const auto* b : r.dimension(dim)) labels[b->key.label] = bucket_x(dim, b->key.label);
    std::vector<std::pair<double, std::string>> ordered;
    for (const auto& [l, x] : labels) ordered.push_back({x, l});
    std::sort(ordered.begin(), ordered.end());
    md << "\n### " << dim << "\n\n";
    std::vector<std::string> h{dim};
    for (const auto& r : runs) h.push_back(r.label);
    md << header(h);
    for (const auto& [x, l] : ordered) {
      std::vector<std::string> c{l};
      for (const auto& r : runs) {
        const BucketMetrics* b = r.bucket(dim, l);
        c.push_back(b ? opt_num(b->ap50_defined, b->ap50) + " / " +
                            opt_num(b->ap70_defined, b->ap70) + " (" +
                            std::to_string(b->cav_steps) + ")"
                      : "-");
      }
      md << row(c);
    }
  }
}

}  // namespace

ReportFiles write_report(const ReportOptions& o) {
  RunStore store(o.db_path);
  std::vector<RunView> runs{load_run_view(store, o.run_id, true)};
  if (o.compare_id) runs.push_back(load_run_view(store, *o.compare_id, true));
  std::vector<RunView> scenario_runs;
  for (const RunInfo& r : store.runs())
    if (r.scenario == runs.front().info.scenario)
      scenario_runs.push_back(load_run_view(store, r.id));

  create_output_dir(o.out_dir);
  ReportFiles files;
  files.plots = write_report_plots(runs, scenario_runs, o.out_dir, files.not_drawn);

  std::ostringstream md;
  md << "# coopsim report: " << runs.front().label;
  if (o.compare_id) md << " vs " << runs.back().label;
  md << "\n\nStore: `" << o.db_path << "`\n\n## Summary\n\n";
  summary(md, runs);
  keyed(md, runs, "timing_mean_ms", "Timing breakdown (mean ms per step)", 2);
  keyed(md, runs, "drops", "Drops by reason", 0);
  keyed(md, runs, "bytes_per_link", "Bytes per link (total)", 0);
  buckets(md, runs);
  md << "\n## Runs of scenario `" << runs.front().info.scenario << "`\n\n";
  md << header(
      {"run", "method", "config", "KB/message", "AP@0.5", "AP@0.7", "collisions", "status"});
  for (const RunView& r : scenario_runs)
    md << row({std::to_string(r.info.id), r.info.method, "`" + r.config.dump() + "`",
               num(r.kb_per_message(), 2), num(r.ap(0.5)), num(r.ap(0.7)),
               totals_num(r, "collisions", 0), r.info.status});
  md << "\n## Plots\n\n";
  for (const auto& p : files.plots) {
    const std::string name = std::filesystem::path(p).filename().string();
    md << "![" << name << "](" << name << ")\n";
  }
  for (const auto& n : files.not_drawn) md << "\nNot drawn: " << n << "\n";
  files.markdown = o.out_dir + "/report.md";
  std::ofstream out(files.markdown);
  out << md.str();
  if (!out) throw Error(files.markdown, "cannot write the report");
  return files;
}

}  // namespace coopsim::server
