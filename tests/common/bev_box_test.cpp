#include <gtest/gtest.h>

#include "coopsim/common/bev_box.hpp"

using namespace coopsim;

static BevBox box(double x, double y, double l, double w, double yaw, double score = 1) {
  BevBox b;
  b.x_m = x;
  b.y_m = y;
  b.length_m = l;
  b.width_m = w;
  b.yaw_rad = yaw;
  b.score = score;
  return b;
}

TEST(BevBox, IdenticalDisjointAndHalfOverlap) {
  EXPECT_NEAR(bev_iou(box(0, 0, 4, 2, 0.3), box(0, 0, 4, 2, 0.3)), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(bev_iou(box(0, 0, 4, 2, 0), box(10, 0, 4, 2, 0)), 0.0);
  // Shifted by half the length: intersection 2x2 = 4, union 8 + 8 - 4 = 12.
  EXPECT_NEAR(bev_iou(box(0, 0, 4, 2, 0), box(2, 0, 4, 2, 0)), 4.0 / 12.0, 1e-12);
}

TEST(BevBox, SquareRotated45HasKnownOverlap) {
  // Unit-area-2 square vs the same rotated 45 deg: intersection is a regular octagon.
  // For a square of side s, the octagon area is 2 (sqrt2 - 1) s^2.
  const double s = 2.0;
  const double inter = 2.0 * (std::sqrt(2.0) - 1.0) * s * s;
  const double expected = inter / (2 * s * s - inter);
  EXPECT_NEAR(bev_iou(box(0, 0, s, s, 0), box(0, 0, s, s, kPi / 4)), expected, 1e-9);
}

TEST(BevBox, CrossedBoxes) {
  // 4x2 box and the same rotated 90 deg: intersection 2x2 = 4, union 8 + 8 - 4.
  EXPECT_NEAR(bev_iou(box(0, 0, 4, 2, 0), box(0, 0, 4, 2, kPi / 2)), 4.0 / 12.0, 1e-9);
}

TEST(BevBox, NmsKeepsHighestAndDropsOverlaps) {
  std::vector<BevBox> b = {box(0, 0, 4, 2, 0, 0.5), box(0.2, 0, 4, 2, 0, 0.9),
                           box(10, 0, 4, 2, 0, 0.7), box(2, 0, 4, 2, 0, 0.6)};
  auto keep = rotated_nms(b, 0.15);
  // 1 (0.9) suppresses 0; 2 is far away; 3 overlaps 1 by IoU ~0.38 > 0.15.
  ASSERT_EQ(keep.size(), 2u);
  EXPECT_EQ(keep[0], 1);
  EXPECT_EQ(keep[1], 2);
  EXPECT_EQ(rotated_nms(b, 0.5).size(), 3u);
}
