#pragma once
// Offline scoring of a method on a dataset split (`coopsim eval`).
//
// Protocol (OpenCOOD's, the default): in each scenario the first CAV in numeric order
// is the ego; every complete frame of the ego is one evaluation frame. The ego's scene
// is the ego and the CAVs within partner_range_m (at most max_partners, nearest first).
// EgoRule::kAll makes every CAV the ego in turn (every complete CAV-frame is an evaluation frame):
// with CAVs that drive apart, the first CAV alone meets few partners, and fusion is
// only measured where there is someone to fuse with. AP is also reported per bucket of
// partners in range (other CAVs within partner_range_m of the ego, the model methods'
// rule: "0" and "1+"), the same buckets for every method, so the gain of fusion is
// visible where it can exist. The GT is the union, by
// vehicle id, of the vehicles listed by the ego and by the CAVs of its scene (the ego
// itself excluded), in the ego's lidar frame; a box is visible when
// any record gives it visible_points != 0. Boxes are scored by DetectionAccumulator,
// masks by SegIouAccumulator (when the dataset has masks and the method returns them),
// messages by ByteStats.
//
// Outputs in out_dir, written as they come: frames.jsonl (one line per frame, flushed),
// then eval.json (summary), pr_curves.json (precision/recall per threshold) and
// bev_<scenario>_<frame>.png for the first png_frames frames (GT green, invisible GT
// grey, predictions red, evaluation area blue, over the GT road/lane masks).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/common/partners.hpp"
#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/eval_method.hpp"
#include "coopsim/server/seg_iou.hpp"

namespace coopsim::server {

enum class EgoRule { kFirst, kAll };

struct EvalConfig {
  std::string data_dir;
  std::string split = "test";
  std::string out_dir = "runs/eval";
  EvalArea area;
  ApSorting sorting = ApSorting::kGlobal;
  std::vector<double> thresholds = {0.3, 0.5, 0.7};
  int png_frames = 2;  // >= 0
  EgoRule egos = EgoRule::kFirst;
  // The ego's scene: the CAVs within partner_range_m, nearest first, at most
  // max_partners (the model methods' partner rule). Their records join the GT union
  // and they make the by-partners buckets.
  double partner_range_m = PartnerRule::kDefaultRangeM;  // common/partners.hpp
  int max_partners = PartnerRule::kDefaultMaxPartners;
  // 0: every evaluation frame; else an evenly strided subset of this many (deterministic).
  std::size_t max_frames = 0;
};

struct EvalSummary {
  std::size_t frames = 0;
  std::vector<ApResult> ap;  // [threshold], the configured sorting
  SegIouResult seg[kNumSegClasses];
  // Per bucket of partners in range ("0", "1+"): frames and AP per threshold.
  struct Bucket {
    std::size_t frames = 0;
    std::vector<ApResult> ap;
  };
  std::map<std::string, Bucket> by_partners;
  std::optional<StatsSummary> bytes_per_message;  // empty when the method sent nothing
  std::string eval_json_path;
  std::vector<std::string> png_paths;
};

EvalSummary run_eval(const EvalConfig& config, EvalMethod& method);

}  // namespace coopsim::server
