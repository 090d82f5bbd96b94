#pragma once
// Anchors, target assignment and the box encoding of the detection head (plain C++).
//
// Anchors sit at the centre of every feature-grid cell (BEV grid / feature stride),
// per cell one pair (yaw 0 and 90 deg) per anchor size of DetectionConfig (anchor a
// has size a / 2 and yaw (a % 2) x 90 deg), indexed [anchor][row][col]:
//   index = (a * rows + row) * cols + col
// which is the flattening of the head's [A, H, W] output.
// Encoding (SECOND/OpenCOOD): d = sqrt(la^2 + wa^2),
//   (dx/d, dy/d, dz/ha, log l/la, log w/wa, log h/ha, dyaw), dyaw wrapped to
//   [-pi/2, pi/2) (a BEV box is the same box turned by pi).
#include <array>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/core_model/config.hpp"

namespace coopsim::core_model {

constexpr int kBoxCode = 7;
using BoxCode = std::array<float, kBoxCode>;

struct AnchorGrid {
  int rows = 0, cols = 0;  // feature grid
  int per_cell = 0;        // DetectionConfig::anchors_per_cell()
  double max_half_diag_m = 0.0;
  std::vector<BevBox> anchors;
  size_t size() const { return anchors.size(); }
};

AnchorGrid make_anchors(const BevGrid& bev, int feature_stride, const DetectionConfig& d);

BoxCode encode_box(const BevBox& gt, const BevBox& anchor);
BevBox decode_box(const BoxCode& code, const BevBox& anchor);

// Per anchor: label 1 positive, 0 negative, -1 ignored; for positives the regression
// target (encoded assigned GT). Positive when IoU >= pos_iou, negative below neg_iou,
// and each GT's best-overlapping anchor is positive too (so small boxes and small
// offsets still train).
struct Targets {
  std::vector<float> labels;    // size = anchors
  std::vector<float> reg;       // anchors x 7 (zero where not positive)
  std::vector<int> matched_gt;  // -1 where not positive
  int positives = 0;
};
Targets assign_targets(const AnchorGrid& anchors, const std::vector<BevBox>& gt,
                       const DetectionConfig& d);

// Scores (probabilities, per anchor) + codes -> boxes above the score threshold,
// rotated NMS, at most max_detections, highest score first.
std::vector<BevBox> decode_detections(const AnchorGrid& anchors, const float* scores,
                                      const float* codes, const DetectionConfig& d);

}  // namespace coopsim::core_model
