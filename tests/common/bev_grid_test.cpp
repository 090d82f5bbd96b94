#include <gtest/gtest.h>

#include "coopsim/common/bev_grid.hpp"

using namespace coopsim;

TEST(BevGrid, DefaultIs256SquareAndCellsRoundTrip) {
  BevGrid g;
  EXPECT_EQ(g.rows(), 256);
  EXPECT_EQ(g.cols(), 256);
  int r = -1, c = -1;
  ASSERT_TRUE(g.cell_of(0.1, -0.1, r, c));
  EXPECT_EQ(c, 128);
  EXPECT_EQ(r, 127);
  EXPECT_FALSE(g.cell_of(51.2, 0, r, c));
  const Vec2 centre = g.cell_centre(127, 128);
  EXPECT_NEAR(centre.x, 0.2, 1e-12);
  EXPECT_NEAR(centre.y, -0.2, 1e-12);
  EXPECT_EQ(BevGrid::square(100.0, 256).rows(), 256);
}

TEST(BevGrid, EgoTransformRoundTrip) {
  Pose ego;
  ego.x_m = 10;
  ego.y_m = -5;
  ego.yaw_rad = kPi / 2;  // facing north
  const Vec2 e = world_to_ego(ego, 10, 0);  // 5 m north of the ego: straight ahead
  EXPECT_NEAR(e.x, 5, 1e-12);
  EXPECT_NEAR(e.y, 0, 1e-12);
  const Vec2 w = ego_to_world(ego, 0, 3);  // 3 m to the left = west
  EXPECT_NEAR(w.x, 7, 1e-12);
  EXPECT_NEAR(w.y, -5, 1e-12);
}
