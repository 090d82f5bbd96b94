#pragma once
// What a report reads from the store about one run, parsed once.
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "coopsim/server/run_store.hpp"

namespace coopsim::server {

struct RunView {
  RunInfo info;
  nlohmann::json totals, config;
  std::vector<BucketMetrics> buckets;
  std::string label;  // "run 3 (core)"

  const BucketMetrics* bucket(const std::string& dim, const std::string& label) const;
  std::vector<const BucketMetrics*> dimension(const std::string& dim) const;
  double ap(double threshold) const;  // all/all; 0 when no step
  double kb_per_message() const;
};

RunView load_run_view(const RunStore& store, std::int64_t run_id);

// Numeric x of a bucket label: partners "7+" -> 7, loss "[0.1,0.3)" -> 0.2 (midpoint).
double bucket_x(const std::string& dimension, const std::string& label);

// The plots of report.hpp, written into out_dir; returns their paths.
std::vector<std::string> write_report_plots(const std::vector<RunView>& runs,
                                            const std::vector<RunView>& scenario_runs,
                                            const std::string& out_dir);

}  // namespace coopsim::server
