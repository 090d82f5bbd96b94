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

// The feature warp and early fusion's point transform agree for general poses (both
// non-zero yaw, a translation of no whole number of cells): the partner's BEV warped
// into the ego frame covers the cells of the BEV of its points moved into the ego frame.
TEST(Warp, WarpedPartnerBevMatchesTheBevOfItsPointsInTheEgoFrame) {
  BevConfig bev;
  bev.grid = BevGrid::square(51.2, 128);  // 0.4 m cells
  PointCloud cloud;                       // solid blocks (2 m x 2 m x 1.5 m) in the partner frame
  for (const auto& [bx, by] : std::vector<std::pair<double, double>>{
           {6.0, 2.0}, {-8.0, 9.0}, {12.5, -7.5}, {-3.0, -14.0}, {17.0, 11.0}})
    for (double dx = -1.0; dx <= 1.0; dx += 0.05)
      for (double dy = -1.0; dy <= 1.0; dy += 0.05) {
        cloud.x.push_back(static_cast<float>(bx + dx));
        cloud.y.push_back(static_cast<float>(by + dy));
        cloud.z.push_back(-1.0f);
        cloud.intensity.push_back(0.5f);
        cloud.label.push_back(0);
        cloud.instance.push_back(0);
        cloud.ring.push_back(0);
      }
  Pose ego, partner;
  ego.x_m = 100.0, ego.y_m = 40.0, ego.yaw_rad = 0.7;
  partner.x_m = 106.3, partner.y_m = 37.9, partner.yaw_rad = 0.7 + 0.45;
  const BevImage in_partner = voxelize(cloud, bev);
  const BevImage in_ego = voxelize(transform_cloud(cloud, partner, ego), bev);
  const torch::Tensor warped =
      warp_features(torch::from_blob(const_cast<float*>(in_partner.data.data()),
                                     {1, in_partner.channels, in_partner.rows, in_partner.cols})
                        .clone(),
                    {relative_pose(ego, partner)}, bev.grid);
  // Occupancy = the density plane (last channel) > 0.
  const int64_t last = in_partner.channels - 1;
  const torch::Tensor want =
      torch::from_blob(const_cast<float*>(in_ego.data.data()),
                       {in_ego.channels, in_ego.rows, in_ego.cols})[last] > 0;
  const torch::Tensor got = warped[0][last] > 0.25;
  const double both = (want & got).sum().item<double>();
  const double either = (want | got).sum().item<double>();
  ASSERT_GT(want.sum().item<double>(), 150.0);
  EXPECT_GT(both / either, 0.8) << "IoU of the occupied cells";
}
