#pragma once
// `coopsim report`: a run's record from the store as report.md plus PNG plots:
//   ap_vs_bytes.png    AP@0.5/0.7 vs KB per message over the runs of the same scenario
//                      (the paper's Table 4 as a curve: runs at different spatial ratios)
//   ap_vs_loss.png     AP@0.5 per observed-loss bucket (x = bucket midpoint)
//   ap_vs_partners.png AP@0.5 per number of partners heard
//   safety.png         collisions and hard brakes per method (latest run of each method
//                      in the scenario)
//   timing.png         mean ms per pipeline stage
// With a comparison run every per-run plot and table holds both runs side by side.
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
};

// Error naming the store and the id when a run is missing; the output folder is
// created if needed.
ReportFiles write_report(const ReportOptions& options);

}  // namespace coopsim::server
