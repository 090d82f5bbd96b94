// report.md and SVG plots of plain `coopsim run` output folders (no store needed).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/server/machine_json.hpp"
#include "coopsim/server/report.hpp"
#include "report_data.hpp"
#include "report_folder_data.hpp"

namespace coopsim::server {

namespace {

using nlohmann::json;

// A summary field by path ("messages/bytes_per_message_mean") as text; "n/a" if absent.
std::string field(const json& summary, const std::string& path, int decimals) {
  const json* j = &summary;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '/')) {
    if (!j->is_object() || !j->contains(part)) return "n/a";
    j = &(*j)[part];
  }
  if (j->is_boolean()) return j->get<bool>() ? "yes" : "no";
  if (j->is_number()) return md_num(j->get<double>(), decimals);
  if (j->is_string()) return j->get<std::string>();
  return "n/a";
}

void summary_table(std::ostringstream& md, const std::vector<FolderRun>& runs) {
  std::vector<std::string> h{""};
  for (const auto& r : runs) h.push_back(r.label);
  md << md_header(h);
  auto line = [&](const std::string& name, auto cell) {
    std::vector<std::string> c{name};
    for (const auto& r : runs) c.push_back(cell(r));
    md << md_row(c);
  };
  auto f = [&](const std::string& name, const std::string& path, int decimals) {
    line(name, [&](const FolderRun& r) { return field(r.summary, path, decimals); });
  };
  f("scenario", "scenario", 0);
  f("method", "method", 0);
  f("seed", "seed", 0);
  f("git commit", "git_commit", 0);
  line("machine", [](const FolderRun& r) {
    const std::string m =
        r.summary.contains("machine") ? machine_summary(r.summary["machine"].dump()) : "";
    return m.empty() ? std::string("not recorded") : m;
  });
  line("steps (done / requested)", [](const FolderRun& r) {
    return field(r.summary, "steps", 0) + " / " + field(r.summary, "steps_requested", 0);
  });
  f("closed loop", "closed_loop", 0);
  f("interrupted", "interrupted", 0);
  f("AP@0.5", "ap50/value", 3);
  f("AP@0.7", "ap70/value", 3);
  line("IoU vehicle / road / lane", [](const FolderRun& r) {
    return field(r.summary, "seg_iou/vehicle/iou", 3) + " / " +
           field(r.summary, "seg_iou/road/iou", 3) + " / " +
           field(r.summary, "seg_iou/lane/iou", 3);
  });
  line("bytes per message (mean / p95)", [](const FolderRun& r) {
    return field(r.summary, "messages/bytes_per_message_mean", 1) + " / " +
           field(r.summary, "messages/bytes_per_message_p95", 1);
  });
  f("partners used (mean per CAV-step)", "messages/partners_used_mean", 2);
  f("links delivered (fraction)", "messages/links_delivered_fraction", 3);
  f("real-time factor", "real_time_factor", 3);
  f("mean step (ms)", "mean_step_ms", 1);
  f("collisions", "safety/collisions", 0);
  f("hard brakes", "safety/hard_brakes", 0);
  f("min TTC (s)", "safety/min_ttc_s", 2);
}

template <typename Map, typename F>
void keyed(std::ostringstream& md, const std::vector<FolderRun>& runs, const std::string& title,
           F map_of, int decimals) {
  std::vector<std::string> labels;
  std::vector<std::map<std::string, double>> per_run;
  for (const auto& r : runs) {
    labels.push_back(r.label);
    auto& m = per_run.emplace_back();
    const Map& src = map_of(r);
    for (const auto& [k, v] : src) m[k] = static_cast<double>(v);
  }
  md << md_keyed_table(title, labels, per_run, decimals);
}

// One curve per run (and per named quantity) of a per-step figure; `value` returns
// false to leave a step out.
template <typename F>
void add_curves(SvgPlot& p, const std::vector<FolderRun>& runs, const std::string& what, F value) {
  for (const FolderRun& r : runs) {
    SvgSeries s;
    s.name = runs.size() > 1 ? what + ", " + r.label : what;
    s.markers = false;
    for (const auto& [step, st] : r.steps) {
      double y = 0;
      if (value(st, y)) s.x.push_back(step), s.y.push_back(y);
    }
    p.series.push_back(s);
  }
}

SvgPlot steps_plot(const std::string& title, const std::string& y_label) {
  SvgPlot p;
  p.title = title, p.x_label = "step", p.y_label = y_label;
  return p;
}

void plots(ReportPlotWriter& w, const std::vector<FolderRun>& runs) {
  SvgBarPlot timing;
  timing.title = "Timing breakdown (timings.jsonl)";
  timing.y_label = "mean ms per CAV-step";
  std::map<std::string, int> stages;
  for (const FolderRun& r : runs)
    for (const auto& [k, v] : r.stage_mean_ms) stages.emplace(k, 0);
  for (const auto& [k, unused] : stages) timing.groups.push_back(k);
  for (const FolderRun& r : runs) {
    timing.series.push_back(r.label);
    std::vector<double> row;
    for (const auto& k : timing.groups)
      row.push_back(r.stage_mean_ms.count(k) ? r.stage_mean_ms.at(k) : 0.0);
    timing.values.push_back(row);
  }
  w.bars("timing.svg", timing);

  SvgPlot t = steps_plot("Time per step", "ms");
  add_curves(t, runs, "agent stages (mean over CAVs)",
             [](const FolderStep& s, double& y) { return s.agents > 0 && (y = s.agent_ms, true); });
  add_curves(t, runs, "raycast of all CAVs", [](const FolderStep& s, double& y) {
    return s.raycast_ms >= 0 && (y = s.raycast_ms, true);
  });
  w.line("timing_over_steps.svg", t);

  SvgPlot kb = steps_plot("Bytes per message over steps", "KB per message (mean over senders)");
  add_curves(kb, runs, "KB per message",
             [](const FolderStep& s, double& y) { return s.senders > 0 && (y = s.kb_out, true); });
  w.line("kb_over_steps.svg", kb);

  SvgPlot det = steps_plot("Detection at IoU 0.5 over steps", "fraction");
  add_curves(det, runs, "precision", [](const FolderStep& s, double& y) {
    return s.tp50 + s.fp50 > 0 && (y = double(s.tp50) / double(s.tp50 + s.fp50), true);
  });
  add_curves(det, runs, "recall (visible GT)", [](const FolderStep& s, double& y) {
    return s.gt_visible > 0 && (y = double(s.tp50) / double(s.gt_visible), true);
  });
  w.line("detection_over_steps.svg", det);

  SvgPlot links = steps_plot("Links and partners over steps", "fraction / count");
  add_curves(links, runs, "links delivered (fraction)", [](const FolderStep& s, double& y) {
    return s.links > 0 && (y = double(s.delivered) / double(s.links), true);
  });
  add_curves(links, runs, "partners used (mean per CAV)", [](const FolderStep& s, double& y) {
    return s.perceptions > 0 && (y = s.partners, true);
  });
  w.line("links_over_steps.svg", links);
}

}  // namespace

ReportFiles write_folder_report(const FolderReportOptions& o) {
  std::vector<FolderRun> runs{load_folder_run(o.run_dir)};
  if (o.compare_dir) runs.push_back(load_folder_run(*o.compare_dir));
  if (runs.size() > 1 && runs[0].label == runs[1].label)  // same folder name: full paths
    for (FolderRun& r : runs) r.label = r.dir + " (" + field(r.summary, "method", 0) + ")";
  const std::string out_dir = o.out_dir.empty() ? o.run_dir : o.out_dir;
  create_output_dir(out_dir);
  ReportPlotWriter w{out_dir, {}, {}};
  plots(w, runs);

  std::ostringstream md;
  md << "# coopsim report: " << runs.front().label;
  if (runs.size() > 1) md << " vs " << runs.back().label;
  md << "\n\nRun folder" << (runs.size() > 1 ? "s" : "") << ":";
  for (const FolderRun& r : runs) md << " `" << r.dir << "`";
  md << " (summary.json and the per-step .jsonl logs)\n\n## Summary\n\n";
  summary_table(md, runs);
  keyed<std::map<std::string, double>>(
      md, runs, "Timing breakdown (mean ms per CAV-step, timings.jsonl)",
      [](const FolderRun& r) -> const std::map<std::string, double>& { return r.stage_mean_ms; },
      2);
  keyed<std::map<std::string, long>>(
      md, runs, "Link outcomes (connectivity.jsonl)",
      [](const FolderRun& r) -> const std::map<std::string, long>& { return r.link_outcomes; }, 0);
  md << "\n## Records read\n\n";
  std::vector<std::string> h{""};
  for (const auto& r : runs) h.push_back(r.label);
  md << md_header(h);
  const std::pair<const char*, long FolderRun::*> files[] = {
      {"timings.jsonl", &FolderRun::timing_lines},
      {"perception.jsonl", &FolderRun::perception_lines},
      {"connectivity.jsonl", &FolderRun::connectivity_lines}};
  for (const auto& [name, member] : files) {
    std::vector<std::string> c{name};
    for (const FolderRun& r : runs) {
      const bool missing = std::find(r.missing.begin(), r.missing.end(), name) != r.missing.end();
      c.push_back(missing ? "missing" : std::to_string(r.*member) + " lines");
    }
    md << md_row(c);
  }
  md << "\n## Plots\n\n";
  for (const auto& p : w.files) {
    const std::string name = std::filesystem::path(p).filename().string();
    md << "![" << name << "](" << name << ")\n";
  }
  for (const auto& n : w.not_drawn) md << "\nNot drawn: " << n << "\n";

  ReportFiles files_out;
  files_out.plots = w.files;
  files_out.not_drawn = w.not_drawn;
  files_out.markdown = out_dir + "/report.md";
  std::ofstream out(files_out.markdown);
  out << md.str();
  if (!out) throw Error(files_out.markdown, "cannot write the report");
  return files_out;
}

}  // namespace coopsim::server
