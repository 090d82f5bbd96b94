#pragma once
// `coopsim report`: a run's record as report.md plus SVG plots (svg_plot.hpp: real text
// in the viewer's font, so labels, axes and legends stay legible; report.md links them).
//
// From the run store (write_report):
//   ap_vs_bytes.svg     AP@0.5/0.7 vs KB per message over the runs of the same scenario
//                       (the paper's Table 4 as a curve: runs at different spatial ratios)
//   ap_vs_loss.svg      AP@0.5 per observed-loss bucket (x = bucket midpoint)
//   ap_vs_partners.svg  AP@0.5 per number of partners heard
//   ap_over_steps.svg   the cumulative AP@0.5 as the run went
//   kb_over_steps.svg   KB per message at each step
//   rtf_over_steps.svg  real-time factor at each step
//   safety.svg          collisions and hard brakes per method (latest run of each method
//                       in the scenario)
//   timing.svg          mean ms per pipeline stage (stage names rotated when long)
// From a plain `coopsim run` output folder (write_folder_report): summary.json,
// timings.jsonl, perception.jsonl, connectivity.jsonl:
//   timing.svg, timing_over_steps.svg, kb_over_steps.svg, detection_over_steps.svg
//   (precision and recall at IoU 0.5 per step), links_over_steps.svg (delivered
//   fraction and partners used per step)
// With a comparison run every per-run plot and table holds both runs side by side. A
// plot with no point to draw is not written; report.md says which and why.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace coopsim::server {

struct ReportOptions {
  std::string db_path;
  std::int64_t run_id = 0;
  std::optional<std::int64_t> compare_id;
  std::string out_dir = ".";
};

struct ReportFiles {
  std::string markdown;
  std::vector<std::string> plots;
  std::vector<std::string> not_drawn;  // "name (why)"
};

// Error naming the store and the id when a run is missing; the output folder is
// created if needed.
ReportFiles write_report(const ReportOptions& options);

struct FolderReportOptions {
  std::string run_dir;                     // a `coopsim run --out` folder
  std::optional<std::string> compare_dir;  // another one, side by side
  std::string out_dir;                     // empty: run_dir
};

// Error naming the file when summary.json is missing or unreadable, or a .jsonl line
// is not a JSON object; a missing .jsonl file only leaves its plots out.
ReportFiles write_folder_report(const FolderReportOptions& options);

}  // namespace coopsim::server
