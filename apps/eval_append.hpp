#pragma once
// `coopsim eval --append-to FILE`: one object per method in a shared eval.json
// (weights/eval.json), merged into what the file already holds (same key replaced):
//
//   {"core": {"ap50": .., "ap70": .., "iou_vehicle": .., "iou_road": .., "iou_lane": ..,
//             "kb_per_message": .., "frames": .., "data": .., "split": .., ...}, ...}
//
// Undefined AP / IoU are null (never NaN); kb_per_message is the mean of bytes per
// message / 1024, 0 for a method that sends nothing.
#include <string>

#include "coopsim/server/eval_runner.hpp"

namespace coopsim::cli {

struct AppendInfo {
  std::string key;            // object name, e.g. "core"
  std::string settings_json;  // the method's settings (weights, ratio)
  std::string data, split, full_eval_json;
};

void append_eval_summary(const std::string& path, const server::EvalSummary& s,
                         const std::vector<double>& thresholds, const AppendInfo& info);

}  // namespace coopsim::cli
