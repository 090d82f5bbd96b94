#include "coopsim/core_model/anchors.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace coopsim::core_model {

namespace {
double wrap_half_pi(double a) {  // into [-pi/2, pi/2)
  a = std::fmod(a + 0.5 * kPi, kPi);
  if (a < 0) a += kPi;
  return a - 0.5 * kPi;
}
double half_diag(const BevBox& b) {
  return 0.5 * std::hypot(b.length_m, b.width_m);
}
}  // namespace

AnchorGrid make_anchors(const BevGrid& bev, int feature_stride, const DetectionConfig& d) {
  AnchorGrid g;
  g.rows = bev.rows() / feature_stride;
  g.cols = bev.cols() / feature_stride;
  const double cell = bev.cell_m * feature_stride;
  g.per_cell = d.anchors_per_cell();
  g.anchors.reserve(static_cast<size_t>(g.per_cell) * g.rows * g.cols);
  for (int a = 0; a < g.per_cell; ++a) {
    const AnchorSize& size = d.anchor_sizes[static_cast<size_t>(a / 2)];
    for (int r = 0; r < g.rows; ++r)
      for (int c = 0; c < g.cols; ++c) {
        BevBox b;
        b.x_m = bev.x_min_m + (c + 0.5) * cell;
        b.y_m = bev.y_min_m + (r + 0.5) * cell;
        b.z_m = size.z_m;
        b.length_m = size.length_m;
        b.width_m = size.width_m;
        b.height_m = size.height_m;
        b.yaw_rad = (a % 2) * 0.5 * kPi;
        g.anchors.push_back(b);
      }
  }
  for (const AnchorSize& s : d.anchor_sizes)
    g.max_half_diag_m = std::max(g.max_half_diag_m, 0.5 * std::hypot(s.length_m, s.width_m));
  return g;
}

BoxCode encode_box(const BevBox& gt, const BevBox& a) {
  const double diag = std::hypot(a.length_m, a.width_m);
  return {static_cast<float>((gt.x_m - a.x_m) / diag),
          static_cast<float>((gt.y_m - a.y_m) / diag),
          static_cast<float>((gt.z_m - a.z_m) / a.height_m),
          static_cast<float>(std::log(gt.length_m / a.length_m)),
          static_cast<float>(std::log(gt.width_m / a.width_m)),
          static_cast<float>(std::log(gt.height_m / a.height_m)),
          static_cast<float>(wrap_half_pi(gt.yaw_rad - a.yaw_rad))};
}

BevBox decode_box(const BoxCode& c, const BevBox& a) {
  const double diag = std::hypot(a.length_m, a.width_m);
  BevBox b;
  b.x_m = a.x_m + c[0] * diag;
  b.y_m = a.y_m + c[1] * diag;
  b.z_m = a.z_m + c[2] * a.height_m;
  // exp of an untrained head can overflow: cap the log-size at e^5 (~150x) of the anchor.
  b.length_m = a.length_m * std::exp(std::min(c[3], 5.0f));
  b.width_m = a.width_m * std::exp(std::min(c[4], 5.0f));
  b.height_m = a.height_m * std::exp(std::min(c[5], 5.0f));
  b.yaw_rad = wrap_angle_rad(a.yaw_rad + c[6]);
  return b;
}

Targets assign_targets(const AnchorGrid& grid, const std::vector<BevBox>& gt,
                       const DetectionConfig& d) {
  const size_t n = grid.size();
  Targets t;
  t.labels.assign(n, 0.0f);
  t.reg.assign(n * kBoxCode, 0.0f);
  t.matched_gt.assign(n, -1);
  if (gt.empty()) return t;
  std::vector<float> best_iou(n, 0.0f);
  std::vector<int> best_gt(n, -1);
  std::vector<double> gt_best_iou(gt.size(), 0.0);
  std::vector<size_t> gt_best_anchor(gt.size(), n);
  for (size_t g = 0; g < gt.size(); ++g) {
    const double reach = half_diag(gt[g]) + grid.max_half_diag_m;
    for (size_t i = 0; i < n; ++i) {
      const BevBox& a = grid.anchors[i];
      if (std::fabs(a.x_m - gt[g].x_m) > reach || std::fabs(a.y_m - gt[g].y_m) > reach) continue;
      const double iou = bev_iou(a, gt[g]);
      if (iou > best_iou[i]) {
        best_iou[i] = static_cast<float>(iou);
        best_gt[i] = static_cast<int>(g);
      }
      if (iou > gt_best_iou[g]) {
        gt_best_iou[g] = iou;
        gt_best_anchor[g] = i;
      }
    }
  }
  for (size_t i = 0; i < n; ++i) {
    if (best_iou[i] >= d.pos_iou) {
      t.labels[i] = 1.0f;
      t.matched_gt[i] = best_gt[i];
    } else if (best_iou[i] >= d.neg_iou) {
      t.labels[i] = -1.0f;
    }
  }
  for (size_t g = 0; g < gt.size(); ++g) {
    const size_t i = gt_best_anchor[g];
    if (i == n) continue;  // GT outside every anchor's reach
    t.labels[i] = 1.0f;
    t.matched_gt[i] = static_cast<int>(g);
  }
  for (size_t i = 0; i < n; ++i) {
    if (t.matched_gt[i] < 0) continue;
    ++t.positives;
    const BoxCode c = encode_box(gt[t.matched_gt[i]], grid.anchors[i]);
    std::copy(c.begin(), c.end(), t.reg.begin() + i * kBoxCode);
  }
  return t;
}

std::vector<BevBox> decode_detections(const AnchorGrid& grid, const float* scores,
                                      const float* codes, const DetectionConfig& d) {
  std::vector<BevBox> cand;
  for (size_t i = 0; i < grid.size(); ++i) {
    if (!(scores[i] >= d.score_threshold)) continue;
    BoxCode c;
    std::copy(codes + i * kBoxCode, codes + (i + 1) * kBoxCode, c.begin());
    BevBox b = decode_box(c, grid.anchors[i]);
    b.score = scores[i];
    cand.push_back(b);
  }
  // NMS is quadratic: keep the best few hundred candidates only.
  std::sort(cand.begin(), cand.end(),
            [](const BevBox& a, const BevBox& b) { return a.score > b.score; });
  if (cand.size() > 1000) cand.resize(1000);
  std::vector<BevBox> out;
  for (int k : rotated_nms(cand, d.nms_iou)) {
    out.push_back(cand[k]);
    if (static_cast<int>(out.size()) >= d.max_detections) break;
  }
  return out;
}

}  // namespace coopsim::core_model
