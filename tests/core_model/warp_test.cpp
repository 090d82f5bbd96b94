#include <gtest/gtest.h>

#include "coopsim/core_model/bev.hpp"
#include "ops.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {
const BevGrid kGrid = BevGrid::square(25.6, 32);  // 0.8 m cells
torch::Tensor random_features() {
  torch::manual_seed(5);
  return torch::rand({1, 3, 32, 32});
}
}  // namespace

TEST(Warp, WholeCellTranslationIsExact) {
  const torch::Tensor f = random_features();
  Pose ego;
  Pose partner;
  partner.x_m = 3 * 0.8;   // 3 cells ahead
  partner.y_m = -2 * 0.8;  // 2 cells to the right
  const torch::Tensor w = warp_features(f, {relative_pose(ego, partner)}, kGrid);
  // Partner cell (r, c) lies at ego cell (r - 2, c + 3).
  const torch::Tensor expected = f.narrow(2, 2, 30).narrow(3, 0, 29);
  const torch::Tensor got = w.narrow(2, 0, 30).narrow(3, 3, 29);
  EXPECT_LT((got - expected).abs().max().item<float>(), 1e-6f);
  // Cells the partner does not cover are zeros.
  EXPECT_EQ(w.narrow(3, 0, 3).abs().max().item<float>(), 0.0f);
  EXPECT_EQ(w.narrow(2, 30, 2).abs().max().item<float>(), 0.0f);
}

TEST(Warp, QuarterTurnOnASymmetricGridIsARot90) {
  const torch::Tensor f = random_features();
  Pose ego;
  Pose partner;
  partner.yaw_rad = kPi / 2;  // partner x axis = ego y axis
  const torch::Tensor w = warp_features(f, {relative_pose(ego, partner)}, kGrid);
  // Ego point (x, y) is partner point (y, -x): ego[r][c] = partner[rows-1-c][r],
  // i.e. a counter-clockwise quarter turn of the [row=y][col=x] array.
  const torch::Tensor expected = torch::rot90(f, 1, {3, 2});
  EXPECT_LT((w - expected).abs().max().item<float>(), 1e-5f);
}

TEST(Warp, IdentityAndManyPartners) {
  const torch::Tensor f = torch::rand({4, 2, 32, 32});
  Pose p;
  const std::vector<Rigid2> id(4, relative_pose(p, p));
  EXPECT_LT((warp_features(f, id, kGrid) - f).abs().max().item<float>(), 1e-6f);
  EXPECT_THROW(warp_features(f, {id[0]}, kGrid), coopsim::Error);
}

TEST(Resample, CellAlignedGridsCropAndPadExactly) {
  const torch::Tensor f = random_features();
  // Central 12.8 m at the same 0.8 m cells: dst (r, c) = src (r + 8, c + 8).
  const torch::Tensor crop = resample(f, kGrid, BevGrid::square(12.8, 16));
  ASSERT_EQ(crop.size(2), 16);
  EXPECT_LT((crop - f.narrow(2, 8, 16).narrow(3, 8, 16)).abs().max().item<float>(), 1e-6f);
  // 51.2 m at 0.8 m: the source sits at offset 16, zeros around it.
  const torch::Tensor pad = resample(f, kGrid, BevGrid::square(51.2, 64));
  // float theta: sampling points within ~1e-6 of the cell centres.
  EXPECT_LT((pad.narrow(2, 16, 32).narrow(3, 16, 32) - f).abs().max().item<float>(), 1e-5f);
  EXPECT_EQ(pad.narrow(2, 0, 16).abs().max().item<float>(), 0.0f);
  EXPECT_NEAR(pad.sum().item<float>(), f.sum().item<float>(), 1e-3f);
}
