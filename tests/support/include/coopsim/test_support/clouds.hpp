#pragma once
// Point clouds in tests: every field of two clouds equal, bit for bit (header-only,
// GoogleTest assertions in the calling test).
#include <gtest/gtest.h>

#include "coopsim/common/point_cloud.hpp"

namespace coopsim::test_support {

inline void expect_same_cloud(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.intensity, b.intensity);
  EXPECT_EQ(a.label, b.label);
  EXPECT_EQ(a.instance, b.instance);
  EXPECT_EQ(a.ring, b.ring);
}

}  // namespace coopsim::test_support
