#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/core_model/bev.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {
PointCloud points(std::initializer_list<std::array<float, 3>> xyz) {
  PointCloud pc;
  for (const auto& p : xyz)
    pc.push_back(p[0], p[1], p[2], 1.0f, SemanticLabel::kRoad, kNoInstance, 0);
  return pc;
}
}  // namespace

TEST(Bev, HeightBinsAndDensityOfHandPlacedPoints) {
  BevConfig c;  // 256 x 256, z in [-3, 1), 10 bins of 0.4 m
  // Cell (row 127, col 128): one point in bin 0, one in bin 9; cell (0, 0): one in bin 4.
  const BevImage img = voxelize(points({{0.1f, -0.1f, -2.9f},
                                        {0.3f, -0.3f, 0.95f},
                                        {-51.0f, -51.0f, -1.2f},
                                        {0.1f, -0.1f, 1.0f},  // z == z_max: outside
                                        {51.2f, 0.0f, 0.0f},  // x == x_max: outside
                                        {0.0f, 0.0f, NAN}}),
                                c);
  ASSERT_EQ(img.channels, 11);
  ASSERT_EQ(img.rows, 256);
  ASSERT_EQ(img.cols, 256);
  EXPECT_EQ(img.at(0, 127, 128), 1.0f);
  EXPECT_EQ(img.at(9, 127, 128), 1.0f);
  EXPECT_EQ(img.at(4, 0, 0), 1.0f);
  EXPECT_NEAR(img.at(10, 127, 128), std::log(3.0) / std::log(64.0), 1e-6);  // n = 2
  EXPECT_NEAR(img.at(10, 0, 0), std::log(2.0) / std::log(64.0), 1e-6);      // n = 1
  double sum = 0;
  for (float v : img.data) sum += v;
  EXPECT_NEAR(sum, 3.0 + std::log(3.0) / std::log(64.0) + std::log(2.0) / std::log(64.0), 1e-5);
}

TEST(Bev, DensitySaturatesAtTheNormCount) {
  BevConfig c;
  PointCloud pc;
  for (int i = 0; i < 100; ++i) pc.push_back(5.05f, 5.05f, -1.0f, 1, SemanticLabel::kRoad, -1, 0);
  const BevImage img = voxelize(pc, c);
  int r, col;
  ASSERT_TRUE(c.grid.cell_of(5.05, 5.05, r, col));
  EXPECT_EQ(img.at(10, r, col), 1.0f);  // log(101)/log(64) > 1 -> 1
}

TEST(Bev, TransformAndHolisticBevPutPartnerPointsInTheEgoFrame) {
  Pose ego;  // at the world origin facing east
  Pose partner;
  partner.x_m = 10.0;
  partner.y_m = 2.0;
  partner.yaw_rad = kPi / 2;  // facing north
  // 3 m ahead of the partner = world (10, 5) = ego (10, 5).
  const PointCloud p = points({{3.0f, 0.0f, -1.0f}});
  const PointCloud t = transform_cloud(p, partner, ego);
  EXPECT_NEAR(t.x[0], 10.0, 1e-5);
  EXPECT_NEAR(t.y[0], 5.0, 1e-5);
  EXPECT_NEAR(t.z[0], -1.0, 1e-6);
  // Seen from the partner, the ego origin is 2 m behind-right... world (0,0) in partner frame:
  const PointCloud back = transform_cloud(points({{0.0f, 0.0f, 0.0f}}), ego, partner);
  EXPECT_NEAR(back.x[0], -2.0, 1e-5);
  EXPECT_NEAR(back.y[0], 10.0, 1e-5);

  BevConfig c;
  const PointCloud ego_pts = points({{-3.0f, 0.0f, -1.0f}});
  const BevImage h = holistic_bev(ego_pts, ego, {{&p, partner}}, c);
  int r, col;
  ASSERT_TRUE(c.grid.cell_of(10.0001, 5.0001, r, col));
  EXPECT_EQ(h.at(5, r, col), 1.0f);  // z = -1 -> bin 5
  ASSERT_TRUE(c.grid.cell_of(-3.0, 0.0, r, col));
  EXPECT_EQ(h.at(5, r, col), 1.0f);
  EXPECT_EQ(merge_clouds(ego_pts, ego, {{&p, partner}}).size(), 2u);
}
