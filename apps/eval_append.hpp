#pragma once
// `coopsim eval --append-to FILE`: one object per method in a shared eval.json
// (weights/eval.json), merged into what the file already holds (same key replaced):
//
//   {"core": {"ap50": .., "ap50_ci": [lo, hi], "ap70": .., "ap70_ci": [..], "iou_vehicle": ..,
//             "iou_vehicle_ci": [..], "iou_road": .., "iou_lane": .., "by_partners": {..},
//             "precision70" / "recall70" (at the operating score), "kb_per_message": ..,
//             "frames": .., "time_steps": .., "data": [roots], "split": .., "perturbation": ..}}
//
// Undefined AP / IoU are null (never NaN), so are intervals without a bootstrap;
// kb_per_message is the mean of bytes per message / 1024, 0 for a method that sends
// nothing.
#include <string>

#include "coopsim/server/eval_runner.hpp"

namespace coopsim::cli {

struct AppendInfo {
  std::string key;                // object name, e.g. "core"
  std::string method;             // the method scored (the rows of a sweep share it)
  std::string settings_json;      // the method's settings (weights, ratio)
  std::vector<std::string> data;  // dataset roots
  std::string split, full_eval_json;
  server::PartnerPerturbation perturbation;
};

void append_eval_summary(const std::string& path, const server::EvalSummary& s,
                         const std::vector<double>& thresholds, const AppendInfo& info);

}  // namespace coopsim::cli
