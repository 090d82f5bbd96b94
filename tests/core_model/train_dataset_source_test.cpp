// The dataset -> TrainingSample adapter on dataset's synthetic OPV2V dataset, whose
// geometry is known exactly: CAV k at x = -15 k (+ 10 m/s * t), y = -1.75 / +1.75 for
// even / odd k, yaw 0, lidar 1.9 m above the ground.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "coopsim/core_model/config.hpp"
#include "coopsim/core_model/dataset_source.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/test_support/synthetic_dataset.hpp"

namespace fs = std::filesystem;
using namespace coopsim;
using namespace coopsim::core_model;

namespace {

class DatasetSourceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("coopsim_train_src_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    dataset::SyntheticSpec spec;
    spec.split = "train";
    spec.num_cavs = 4;
    spec.num_frames = 2;
    dataset::write_synthetic_dataset(root_.string(), spec);
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  DatasetSourceConfig config(double range_m, int max_partners) const {
    DatasetSourceConfig c;
    c.roots = {root_.string()};
    c.split = "train";
    c.comm_range_m = range_m;
    c.max_partners = max_partners;
    return c;
  }
  // Index of the sample (ego, frame): the index is frame-major, CAVs in numeric order.
  static std::size_t index_of(int ego, int frame) { return frame * 4 + ego; }

  static fs::path root_;
};
fs::path DatasetSourceTest::root_;

}  // namespace

TEST(SelectPartners, WithinRangeNearestFirstCapped) {
  Pose ego;
  std::vector<Pose> c(4);
  c[0].x_m = 50;                 // 50 m
  c[1].x_m = -10;                // 10 m
  c[2].y_m = 71;                 // out of range
  c[3].x_m = 30, c[3].y_m = 40;  // exactly 50 m: ties keep input order
  EXPECT_EQ(select_partners(ego, c, 70.0, 7), (std::vector<std::size_t>{1, 0, 3}));
  EXPECT_EQ(select_partners(ego, c, 70.0, 2), (std::vector<std::size_t>{1, 0}));
  EXPECT_TRUE(select_partners(ego, c, 5.0, 7).empty());
}

TEST(SegLabels, NearestMaskCellWithPriority) {
  // Mask grid 4 x 4 cells of 1 m over [-2, 2]^2; BEV grid 8 x 8 cells of 0.5 m.
  const BevGrid mask = BevGrid::square(4.0, 4), bev = BevGrid::square(4.0, 8);
  Image road(4, 4, 1, 255), lane(4, 4, 1, 0), vehicle(4, 4, 1, 0);
  *vehicle.at(0, 0) = 255;  // PNG top-left: x in [-2, -1), y in [1, 2)
  *lane.at(0, 0) = 255;     // under the vehicle: vehicle wins
  *lane.at(3, 3) = 255;     // PNG bottom-right: x in [1, 2), y in [-2, -1)
  *road.at(1, 3) = 0;       // x in [-1, 0), y in [-2, -1): background
  const auto l = seg_labels_from_masks(road, lane, vehicle, mask, bev);
  ASSERT_EQ(l.size(), 64u);
  auto at = [&](int row, int col) { return l[row * 8 + col]; };
  for (int r : {6, 7})
    for (int c : {0, 1}) EXPECT_EQ(at(r, c), kSegVehicle) << r << "," << c;
  for (int r : {0, 1})
    for (int c : {6, 7}) EXPECT_EQ(at(r, c), kSegLane);
  for (int r : {0, 1})
    for (int c : {2, 3}) EXPECT_EQ(at(r, c), kSegBackground);
  EXPECT_EQ(at(4, 4), kSegRoad);
  // A BEV grid larger than the mask grid: outside cells are background.
  const auto wide = seg_labels_from_masks(road, lane, vehicle, mask, BevGrid::square(8.0, 8));
  EXPECT_EQ(wide[0], kSegBackground);
  EXPECT_EQ(wide[4 * 8 + 4], kSegRoad);
  // Masks that do not match their grid are refused.
  EXPECT_THROW(seg_labels_from_masks(Image(3, 4, 1), lane, vehicle, mask, bev), Error);
}

TEST_F(DatasetSourceTest, PartnersWithinRangeOnly) {
  const BevGrid grid;  // default +-51.2 m
  const DatasetSampleSource all(config(40.0, 7), grid);
  ASSERT_EQ(all.size(), 8u);  // 4 CAVs x 2 frames, every CAV an ego
  // CAV 0: CAV 1 at 15.4 m, CAV 2 at 30 m, CAV 3 at 45.1 m (out of range).
  const TrainingSample s = all.sample(index_of(0, 1));
  ASSERT_EQ(s.partner_poses.size(), 2u);
  ASSERT_EQ(s.partner_clouds.size(), 2u);
  EXPECT_NEAR(s.partner_poses[0].x_m - s.ego_pose.x_m, -15.0, 1e-6);
  EXPECT_NEAR(s.partner_poses[1].x_m - s.ego_pose.x_m, -30.0, 1e-6);
  EXPECT_GT(s.partner_clouds[0].size(), 0u);
  // The cap keeps the nearest.
  const DatasetSampleSource one(config(40.0, 1), grid);
  const TrainingSample s1 = one.sample(index_of(0, 1));
  ASSERT_EQ(s1.partner_poses.size(), 1u);
  EXPECT_NEAR(s1.partner_poses[0].x_m - s1.ego_pose.x_m, -15.0, 1e-6);
  // CAV 3 at 70 m range sees all three others, nearest (CAV 2) first.
  const TrainingSample s3 = DatasetSampleSource(config(70.0, 7), grid).sample(index_of(3, 0));
  ASSERT_EQ(s3.partner_poses.size(), 3u);
  EXPECT_NEAR(s3.partner_poses[0].x_m - s3.ego_pose.x_m, 15.0, 1e-6);
  EXPECT_NEAR(s3.partner_poses[2].x_m - s3.ego_pose.x_m, 45.0, 1e-6);
  // max_samples: an evenly strided subset.
  DatasetSourceConfig sub = config(70.0, 7);
  sub.max_samples = 3;
  EXPECT_EQ(DatasetSampleSource(sub, grid).size(), 3u);
}

TEST_F(DatasetSourceTest, GtBoxesInEgoFrameVisibleInsideGrid) {
  const BevGrid grid;
  const DatasetSampleSource src(config(70.0, 7), grid);
  const TrainingSample s = src.sample(index_of(1, 1));  // ego CAV 1 at (-15 + 1, 1.75)
  EXPECT_NEAR(s.ego_pose.x_m, -14.0, 1e-6);
  EXPECT_NEAR(s.ego_pose.y_m, 1.75, 1e-6);
  // CAV 0 (a GT vehicle for CAV 1) at world (1, -1.75): ego frame (15, -3.5); box centre
  // z = 0.75 (half of 1.5 m) - 1.9 (lidar height) = -1.15.
  int found = 0;
  for (const BevBox& b : s.gt_boxes) {
    if (std::abs(b.x_m - 15.0) < 1e-6 && std::abs(b.y_m + 3.5) < 1e-6) {
      ++found;
      EXPECT_NEAR(b.z_m, -1.15, 1e-6);
      EXPECT_NEAR(b.length_m, 4.5, 1e-9);
      EXPECT_NEAR(b.width_m, 1.8, 1e-9);
      EXPECT_NEAR(b.yaw_rad, 0.0, 1e-9);
    }
    // Hidden vehicle 900 (world (30, 30), no lidar point) and far 901 (x = 81) are out.
    EXPECT_FALSE(std::abs(b.x_m - 44.0) < 1.0 && std::abs(b.y_m - 28.25) < 1.0);
    EXPECT_LT(std::abs(b.x_m), 51.2);
    EXPECT_LT(std::abs(b.y_m), 51.2);
  }
  EXPECT_EQ(found, 1);
  // Expected count from the records: visible, centre inside the grid, not the ego.
  const dataset::DatasetReader reader(root_.string());
  const auto rec = reader.load_frame("train", "synthetic", 1, 1, false);
  std::size_t expected = 0;
  for (const auto& o : rec.objects) {
    const Vec2 p = world_to_ego(rec.lidar_pose, o.box.pose.x_m, o.box.pose.y_m);
    int row = 0, col = 0;
    if (o.visible() && grid.cell_of(p.x, p.y, row, col)) ++expected;
  }
  EXPECT_EQ(s.gt_boxes.size(), expected);
  EXPECT_GE(expected, 3u);
}

TEST_F(DatasetSourceTest, SegLabelsOnTheBevGrid) {
  const BevGrid grid = BevGrid::square(25.6, 64);  // 0.4 m cells; mask grid 100 m / 64
  const TrainingSample s = DatasetSampleSource(config(70.0, 7), grid).sample(index_of(0, 0));
  ASSERT_EQ(s.seg_labels.size(), 64u * 64u);
  // The road is |y_world| <= 3.5 m; CAV 0 drives at y = -1.75, so ego y in [-1.75, 5.25]
  // is road (or lane/vehicle on it) and |y_ego| > 12 m is background.
  int road_like = 0, background_far = 0, far = 0;
  for (int r = 0; r < 64; ++r) {
    for (int c = 0; c < 64; ++c) {
      const Vec2 p = grid.cell_centre(r, c);
      const auto v = s.seg_labels[r * 64 + c];
      if (p.y > 0.0 && p.y < 3.5 && v != kSegBackground) ++road_like;
      if (std::abs(p.y) > 12.0) ++far, background_far += v == kSegBackground;
    }
  }
  EXPECT_GT(road_like, 64 * 6);  // most of the ~8 rows of 64 cells
  EXPECT_EQ(background_far, far);
}

TEST_F(DatasetSourceTest, MissingSplitIsAnError) {
  DatasetSourceConfig c = config(70.0, 7);
  c.split = "nope";
  try {
    DatasetSampleSource src(c, BevGrid{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("split 'nope' not found"), std::string::npos);
  }
}
