#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/core_model/anchors.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {
// The hand-computed IoUs below use one OPV2V car anchor, 3.9 x 1.6 x 1.56 m.
DetectionConfig one_car_size() {
  DetectionConfig d;
  d.anchor_sizes = {{3.9, 1.6, 1.56, -1.12}};
  return d;
}
// 16 m square at 0.4 m, stride 2 -> 20 x 20 feature cells of 0.8 m, 800 anchors.
AnchorGrid grid16(const DetectionConfig& d) {
  return make_anchors(BevGrid::square(16.0, 40), 2, d);
}
size_t index(const AnchorGrid& g, int a, int r, int c) {
  return (static_cast<size_t>(a) * g.rows + r) * g.cols + c;
}
BevBox like(const BevBox& a, double dx, double dy) {
  BevBox b = a;
  b.x_m += dx, b.y_m += dy;
  return b;
}
}  // namespace

TEST(Anchors, LayoutIsAnchorRowCol) {
  const DetectionConfig d = one_car_size();
  const AnchorGrid g = grid16(d);
  ASSERT_EQ(g.size(), 800u);
  const BevBox& a = g.anchors[index(g, 1, 3, 5)];
  EXPECT_NEAR(a.x_m, -8.0 + 5.5 * 0.8, 1e-9);
  EXPECT_NEAR(a.y_m, -8.0 + 3.5 * 0.8, 1e-9);
  EXPECT_NEAR(a.yaw_rad, kPi / 2, 1e-12);
  EXPECT_EQ(a.length_m, 3.9);
}

TEST(Anchors, EncodeDecodeRoundTrip) {
  const DetectionConfig d = one_car_size();
  const AnchorGrid g = grid16(d);
  const BevBox& a = g.anchors[index(g, 1, 10, 10)];
  BevBox gt;
  gt.x_m = a.x_m + 0.37, gt.y_m = a.y_m - 1.1, gt.z_m = -0.9;
  gt.length_m = 4.6, gt.width_m = 1.9, gt.height_m = 1.7, gt.yaw_rad = 2.9;
  const BoxCode code = encode_box(gt, a);
  EXPECT_NEAR(code[0], 0.37 / std::hypot(3.9, 1.6), 1e-6);
  EXPECT_NEAR(code[5], std::log(1.7 / 1.56), 1e-6);
  EXPECT_GE(code[6], -kPi / 2);
  EXPECT_LT(code[6], kPi / 2);
  const BevBox b = decode_box(code, a);
  EXPECT_NEAR(b.x_m, gt.x_m, 1e-5);
  EXPECT_NEAR(b.y_m, gt.y_m, 1e-5);
  EXPECT_NEAR(b.z_m, gt.z_m, 1e-5);
  EXPECT_NEAR(b.length_m, 4.6, 1e-5);
  EXPECT_NEAR(b.width_m, 1.9, 1e-5);
  EXPECT_NEAR(b.height_m, 1.7, 1e-5);
  // yaw 2.9 seen as 2.9 - pi: the same BEV box.
  EXPECT_NEAR(std::fabs(std::sin(b.yaw_rad - gt.yaw_rad)), 0.0, 1e-5);
  EXPECT_NEAR(bev_iou(b, gt), 1.0, 1e-5);
}

TEST(Anchors, HandMadeAssignment) {
  const DetectionConfig d = one_car_size();
  const AnchorGrid g = grid16(d);
  const BevBox gt = g.anchors[index(g, 0, 10, 10)];
  const Targets t = assign_targets(g, {gt}, d);
  // IoU with yaw-0 anchors at dx = 0, +-0.8: 1, 4.96/7.52 = 0.66 -> positive;
  // dx = +-1.6: 3.68/8.8 = 0.42, dy = +-0.8: 3.12/9.36 = 0.33, the 90 deg twin
  // 2.56/9.92 = 0.26 -> negative. So exactly three positives.
  EXPECT_EQ(t.positives, 3);
  EXPECT_EQ(t.labels[index(g, 0, 10, 10)], 1.0f);
  EXPECT_EQ(t.labels[index(g, 0, 10, 9)], 1.0f);
  EXPECT_EQ(t.labels[index(g, 0, 10, 11)], 1.0f);
  EXPECT_EQ(t.labels[index(g, 0, 10, 12)], 0.0f);
  EXPECT_EQ(t.labels[index(g, 0, 11, 10)], 0.0f);
  EXPECT_EQ(t.labels[index(g, 1, 10, 10)], 0.0f);
  for (int k = 0; k < 7; ++k) EXPECT_EQ(t.reg[index(g, 0, 10, 10) * 7 + k], 0.0f);
  EXPECT_NEAR(t.reg[index(g, 0, 10, 11) * 7 + 0], -0.8 / std::hypot(3.9, 1.6), 1e-6);

  // Shifted by half a cell: dx = +-0.4 -> 5.6/6.88 = 0.81 (positive), dx = +-1.2 ->
  // 4.32/8.16 = 0.53 (ignored band [0.45, 0.6)).
  const Targets h = assign_targets(g, {like(gt, 0.4, 0.0)}, d);
  EXPECT_EQ(h.positives, 2);
  EXPECT_EQ(h.labels[index(g, 0, 10, 10)], 1.0f);
  EXPECT_EQ(h.labels[index(g, 0, 10, 11)], 1.0f);
  EXPECT_EQ(h.labels[index(g, 0, 10, 9)], -1.0f);
  EXPECT_EQ(h.labels[index(g, 0, 10, 12)], -1.0f);

  // A small box never reaches 0.6 (3 x 1.2 m: IoU 3.6/6.24 = 0.58 at its own anchor,
  // 3.18/6.66 = 0.48 at the neighbours): its best anchor is made positive anyway.
  BevBox small = like(gt, 0.0, 0.0);
  small.length_m = 3.0, small.width_m = 1.2;
  const Targets s = assign_targets(g, {small}, d);
  EXPECT_EQ(s.positives, 1);
  EXPECT_EQ(s.labels[index(g, 0, 10, 10)], 1.0f);
  EXPECT_EQ(s.matched_gt[index(g, 0, 10, 10)], 0);
  EXPECT_EQ(s.labels[index(g, 0, 10, 11)], -1.0f);
}

TEST(Anchors, DecodeThresholdsAndSuppresses) {
  const DetectionConfig d = one_car_size();
  const AnchorGrid g = grid16(d);
  std::vector<float> scores(g.size(), 0.1f), codes(g.size() * 7, 0.0f);
  scores[index(g, 0, 10, 10)] = 0.9f;   // a box
  scores[index(g, 0, 10, 11)] = 0.8f;   // overlaps it by 0.66 > 0.15: suppressed
  scores[index(g, 0, 2, 2)] = 0.3f;     // separate box
  scores[index(g, 0, 15, 15)] = 0.24f;  // below 0.25
  const std::vector<BevBox> out = decode_detections(g, scores.data(), codes.data(), d);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_FLOAT_EQ(out[0].score, 0.9f);
  EXPECT_NEAR(out[0].x_m, g.anchors[index(g, 0, 10, 10)].x_m, 1e-9);
  EXPECT_FLOAT_EQ(out[1].score, 0.3f);
}

TEST(Anchors, VehicleClassSizesGiveTrucksAndBusesTheirOwnPositiveAnchors) {
  DetectionConfig d;  // core_model/configs/vehicle_classes.yaml
  d.anchor_sizes = {{4.5, 1.8, 1.5, -1.15}, {12.0, 2.5, 3.4, -0.2}};
  const AnchorGrid g = make_anchors(BevGrid::square(32.0, 80), 2, d);
  ASSERT_EQ(d.anchors_per_cell(), 4);
  ASSERT_EQ(g.size(), 4u * 40 * 40);
  EXPECT_EQ(g.anchors[index(g, 2, 0, 0)].length_m, 12.0);
  EXPECT_NEAR(g.anchors[index(g, 3, 0, 0)].yaw_rad, kPi / 2, 1e-12);
  // A 12 x 2.55 m bus on an anchor centre: positives on the truck size only.
  BevBox bus = g.anchors[index(g, 2, 20, 20)];
  bus.width_m = 2.55, bus.height_m = 3.2;
  const Targets t = assign_targets(g, {bus}, d);
  ASSERT_GT(t.positives, 1);
  for (size_t i = 0; i < g.size(); ++i) {
    if (t.labels[i] != 1.0f) continue;
    EXPECT_EQ(g.anchors[i].length_m, 12.0) << "a car anchor matched the bus at " << i;
    EXPECT_GE(bev_iou(g.anchors[i], bus), d.pos_iou);
  }
  // A car still matches the car size.
  BevBox car = g.anchors[index(g, 0, 10, 10)];
  const Targets c = assign_targets(g, {car}, d);
  EXPECT_EQ(c.labels[index(g, 0, 10, 10)], 1.0f);
  EXPECT_NE(c.labels[index(g, 2, 10, 10)], 1.0f);
}
