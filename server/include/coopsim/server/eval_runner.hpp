#pragma once
// Offline scoring of a method on a dataset split (`coopsim eval`).
//
// Protocol (OpenCOOD's): in each scenario the first CAV in numeric order is the ego;
// every complete frame of the ego is one evaluation frame. The GT is the union, by
// vehicle id, of the vehicles listed by the ego and by every other CAV with that frame
// complete (the ego itself excluded), in the ego's lidar frame; a box is visible when
// any record gives it visible_points != 0. Boxes are scored by DetectionAccumulator,
// masks by SegIouAccumulator (when the dataset has masks and the method returns them),
// messages by ByteStats.
//
// Outputs in out_dir, written as they come: frames.jsonl (one line per frame, flushed),
// then eval.json (summary), pr_curves.json (precision/recall per threshold) and
// bev_<scenario>_<frame>.png for the first png_frames frames (GT green, invisible GT
// grey, predictions red, evaluation area blue, over the GT road/lane masks).
#include <optional>
#include <string>
#include <vector>

#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/eval_method.hpp"
#include "coopsim/server/seg_iou.hpp"

namespace coopsim::server {

struct EvalConfig {
  std::string data_dir;
  std::string split = "test";
  std::string out_dir = "runs/eval";
  EvalArea area;
  ApSorting sorting = ApSorting::kGlobal;
  std::vector<double> thresholds = {0.3, 0.5, 0.7};
  int png_frames = 2;  // >= 0
};

struct EvalSummary {
  std::size_t frames = 0;
  std::vector<ApResult> ap;  // [threshold], the configured sorting
  SegIouResult seg[kNumSegClasses];
  std::optional<StatsSummary> bytes_per_message;  // empty when the method sent nothing
  std::string eval_json_path;
  std::vector<std::string> png_paths;
};

EvalSummary run_eval(const EvalConfig& config, EvalMethod& method);

}  // namespace coopsim::server
