#pragma once
// Everything `coopsim eval` scores over its frames (detection overall and by partners
// bucket, segmentation, bytes, the bootstrap's per-time-step record), fed one method
// output at a time; then eval.json's content.
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/bootstrap.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/eval_method.hpp"
#include "coopsim/server/eval_runner.hpp"
#include "coopsim/server/seg_iou.hpp"

namespace coopsim::server {

// One ego-frame as the runner planned it.
struct WorkItem {
  std::size_t root = 0;  // index into EvalConfig::data_dirs
  std::string scenario;
  std::int64_t ego = 0;
  std::vector<std::int64_t> others;
  int frame = 0;
};

struct EvalScores {
  explicit EvalScores(const EvalConfig& cfg)
      : cfg(cfg), det(cfg.area, cfg.thresholds), boot(cfg.thresholds) {}

  // Scores one frame (in_range: the scene's partners, for the bucket); returns its
  // frames.jsonl line.
  nlohmann::json add(const WorkItem& w, std::size_t index, const EvalFrame& f,
                     const MethodOutput& out, std::size_t in_range, const std::string& method);

  // eval.json's content (and the PR curves into `curves`), filling `summary`; runs the
  // bootstrap when configured.
  nlohmann::json to_json_summary(const EvalMethod& method, std::size_t frames, EvalSummary& summary,
                                 nlohmann::json& curves) const;

  const EvalConfig& cfg;
  DetectionAccumulator det;
  std::map<std::string, DetectionAccumulator> det_by_partners;
  std::map<std::string, std::size_t> frames_by_partners;
  SegIouAccumulator seg;
  ByteStats bytes;
  TimeStepBootstrap boot;
};

}  // namespace coopsim::server
