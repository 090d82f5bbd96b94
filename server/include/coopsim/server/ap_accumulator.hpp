#pragma once
// Detection average precision (AP) over a dataset split, OPV2V/OpenCOOD style.
//
//   matching:    per frame, predictions in descending score; each one takes the unmatched
//                *visible* ground-truth (GT) box with the highest BEV IoU; IoU >= threshold
//                is a true positive (TP), otherwise a false positive (FP). Each GT box is
//                matched at most once (a duplicate is an FP).
//   visibility:  a GT box with visible == false (no lidar point of any CAV hit it) is
//                neither a TP nor a false negative; a prediction that overlaps only such a
//                box (IoU >= threshold with an invisible box, with no visible box left to
//                take) is ignored, not an FP (KITTI's "don't care" rule).
//   area:        boxes whose centre lies outside the EvalArea are dropped from both the
//                predictions and the GT before matching.
//   AP:          all-point (VOC 2010) interpolation of the precision/recall curve. By
//                default the TP/FP flags of all frames are pooled and sorted globally by
//                score (OpenCOOD's eval_utils); ApSorting::kPerFrame computes AP in each
//                frame that has GT and averages those.
//   undefined:   with no visible GT in the area AP is undefined: ApResult::defined is
//                false with a reason, and value is 0 (never NaN).
// Boxes are in one frame per add_frame() call (the ego frame of the evaluating CAV).
#include <cstddef>
#include <string>
#include <vector>

#include "coopsim/common/bev_box.hpp"

namespace coopsim::server {

// The evaluation area in the ego frame: a rectangle |x| <= half_x_m, |y| <= half_y_m,
// or (radius_m > 0) a disc |(x, y)| <= radius_m. Default: OPV2V's 51.2 m square.
struct EvalArea {
  double half_x_m = 51.2;
  double half_y_m = 51.2;
  double radius_m = 0.0;  // > 0 selects the disc instead of the rectangle

  bool contains(double x_m, double y_m) const;
  static EvalArea square(double half_m) { return EvalArea{half_m, half_m, 0.0}; }
  static EvalArea disc(double radius_m) { return EvalArea{0.0, 0.0, radius_m}; }
};

// A ground-truth box plus whether any lidar point saw it.
struct GtBox {
  BevBox box;
  bool visible = true;
};

enum class ApSorting { kGlobal, kPerFrame };

struct PrPoint {
  double recall = 0, precision = 0, score = 0;
};

struct ApResult {
  bool defined = false;
  double value = 0.0;      // in [0, 1]; 0 when undefined
  std::string reason;      // why undefined (empty when defined)
  std::size_t num_gt = 0;  // visible GT boxes in the area, all frames
  std::size_t num_tp = 0, num_fp = 0, num_ignored = 0;
  std::size_t frames_scored = 0;  // per-frame variant: frames with GT that were averaged
  std::vector<PrPoint> curve;     // global variant: one point per counted prediction
};

// What the matcher decided for one prediction.
enum class MatchOutcome { kTruePositive, kFalsePositive, kIgnored };

// Matches one frame at one threshold (no area filter here). Returns one outcome per
// prediction, in the order of `preds`.
std::vector<MatchOutcome> match_frame(const std::vector<BevBox>& preds,
                                      const std::vector<GtBox>& gts, double iou_threshold);

// VOC 2010 all-point interpolated AP of a recall/precision sequence (recall ascending).
double voc_ap(const std::vector<double>& recall, const std::vector<double>& precision);

// One frame matched at every threshold after the area filter: what add_frame() and the
// live server's IncrementalAp (live_ap.hpp) both build on, so both match alike.
// Throws coopsim::Error on a prediction with a non-finite position or score.
struct AreaMatch {
  std::vector<double> scores;                      // predictions in the area, input order
  std::vector<std::vector<MatchOutcome>> outcome;  // [threshold][prediction]
  std::size_t gt_visible = 0, gt_invisible = 0;
};
AreaMatch match_in_area(const std::vector<BevBox>& preds, const std::vector<GtBox>& gts,
                        const EvalArea& area, const std::vector<double>& thresholds);

// What add_frame() decided for one frame (after the area filter), per threshold.
struct FrameCounts {
  std::size_t predictions = 0, gt_visible = 0, gt_invisible = 0;
  std::vector<std::size_t> tp, fp, ignored;  // [threshold]
};

class DetectionAccumulator {
 public:
  explicit DetectionAccumulator(EvalArea area = {},
                                std::vector<double> thresholds = {0.3, 0.5, 0.7});

  // Adds one frame's predictions and GT (same frame of reference). Matching happens
  // here for every threshold, so memory stays O(predictions), not O(boxes^2).
  FrameCounts add_frame(const std::vector<BevBox>& preds, const std::vector<GtBox>& gts);
  // The same with the frame already matched (match_in_area with this accumulator's
  // area and thresholds): one matching feeds several accumulators and the bootstrap.
  FrameCounts add_match(const AreaMatch& m);

  // AP at one of the thresholds given at construction (Error otherwise).
  ApResult ap(double iou_threshold, ApSorting sorting = ApSorting::kGlobal) const;

  // Precision and recall of the predictions with score >= min_score (a method's
  // operating point, e.g. detection.score_threshold, while AP uses the whole curve).
  struct OperatingPoint {
    bool defined = false;  // false without visible GT
    double precision = 0, recall = 0;
    std::size_t tp = 0, fp = 0, num_gt = 0;
  };
  OperatingPoint at_score(double iou_threshold, double min_score) const;

  const std::vector<double>& thresholds() const { return thresholds_; }
  std::size_t frames() const { return frames_; }
  const EvalArea& area() const { return area_; }

 private:
  struct Scored {
    double score;
    std::size_t frame;
    MatchOutcome outcome;
  };
  std::size_t threshold_index(double iou_threshold) const;

  EvalArea area_;
  std::vector<double> thresholds_;
  std::size_t frames_ = 0;
  std::vector<std::vector<Scored>> scored_;  // [threshold][prediction]
  std::vector<std::size_t> gt_per_frame_;    // visible GT in area, per frame
};

}  // namespace coopsim::server
