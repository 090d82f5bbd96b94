#include "augment.hpp"

#include <gtest/gtest.h>

#include "coopsim/core_model/bev.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;
using coopsim::core_model::synth::car;

namespace {

// Ego and one partner at general poses (yaw, height offset); the partner's cloud is the
// same scene seen from its own frame.
TrainingSample two_agent_sample(const BevGrid& g) {
  const std::vector<BevBox> boxes = {car(3, 1, 0.0), car(-6, -2, kPi / 2), car(5, -6, 0.7)};
  TrainingSample s;
  s.ego_pose = {100.0, -40.0, 2.0, 0.3, 0.0, 0.0};
  s.ego_cloud = synth::scene_cloud(boxes, 1);
  s.gt_boxes = boxes;
  s.seg_labels = synth::scene_labels(boxes, g);
  const Pose partner{104.0, -35.0, 2.4, 1.1, 0.0, 0.0};
  s.partner_clouds.push_back(transform_cloud(synth::scene_cloud(boxes, 2), s.ego_pose, partner));
  s.partner_poses.push_back(partner);
  return s;
}

// Is (x, y, z) in the ego frame inside box b, up to tol_m (surface points lie on it)?
bool in_box(const BevBox& b, double x, double y, double z, double tol_m) {
  const double dx = x - b.x_m, dy = y - b.y_m;
  const double lx = std::cos(b.yaw_rad) * dx + std::sin(b.yaw_rad) * dy;
  const double ly = -std::sin(b.yaw_rad) * dx + std::cos(b.yaw_rad) * dy;
  return std::abs(lx) <= 0.5 * b.length_m + tol_m && std::abs(ly) <= 0.5 * b.width_m + tol_m &&
         std::abs(z - b.z_m) <= 0.5 * b.height_m + tol_m;
}

// Every vehicle point of every agent, moved into the ego frame by the sample's poses,
// lies in the box of its instance. Returns how many points were checked.
int expect_points_in_their_boxes(const TrainingSample& s) {
  std::vector<PointCloud> clouds = {s.ego_cloud};
  for (size_t j = 0; j < s.partner_clouds.size(); ++j)
    clouds.push_back(transform_cloud(s.partner_clouds[j], s.partner_poses[j], s.ego_pose));
  int checked = 0;
  for (const PointCloud& pc : clouds)
    for (size_t i = 0; i < pc.size(); ++i) {
      if (pc.instance[i] == kNoInstance) continue;
      const BevBox& b = s.gt_boxes.at(static_cast<size_t>(pc.instance[i]));
      EXPECT_TRUE(in_box(b, pc.x[i], pc.y[i], pc.z[i], 0.01))
          << "point " << pc.x[i] << "," << pc.y[i] << "," << pc.z[i] << " box " << b.x_m << ","
          << b.y_m;
      ++checked;
    }
  return checked;
}

}  // namespace

TEST(Augment, BoxesStayOnTheirPointsForEveryAgent) {
  const BevGrid g = BevGrid::square(25.6, 64);
  const TrainingSample before = two_agent_sample(g);
  ASSERT_EQ(expect_points_in_their_boxes(before), 2 * 3 * 300);  // the fixture is right
  for (const bool flip : {false, true})
    for (const double yaw_deg : {-40.0, 25.0})
      for (const double scale : {0.95, 1.05}) {
        SCOPED_TRACE(testing::Message()
                     << "flip " << flip << " yaw " << yaw_deg << " scale " << scale);
        TrainingSample s = before;
        augment_sample(s, {flip, deg_to_rad(yaw_deg), scale}, g);
        ASSERT_EQ(s.gt_boxes.size(), 3u);
        EXPECT_EQ(expect_points_in_their_boxes(s), 2 * 3 * 300);
        EXPECT_EQ(s.ego_pose.x_m, before.ego_pose.x_m);  // the ego pose is kept
        // The partner's points in the ego frame are A times where they were.
        const PointCloud was =
            transform_cloud(before.partner_clouds[0], before.partner_poses[0], before.ego_pose);
        const PointCloud now = transform_cloud(s.partner_clouds[0], s.partner_poses[0], s.ego_pose);
        const double c = std::cos(deg_to_rad(yaw_deg)), sn = std::sin(deg_to_rad(yaw_deg));
        size_t k = 0;  // both keep the points inside the grid, in order
        for (size_t i = 0; i < was.size(); ++i) {
          int r = 0, col = 0;
          if (!g.cell_of(was.x[i], was.y[i], r, col)) continue;
          ASSERT_LT(k, now.size());
          const double x = was.x[i], y = flip ? -was.y[i] : was.y[i];
          EXPECT_NEAR(now.x[k], scale * (c * x - sn * y), 1e-3);
          EXPECT_NEAR(now.y[k], scale * (sn * x + c * y), 1e-3);
          EXPECT_NEAR(now.z[k], scale * was.z[i], 1e-3);
          ++k;
        }
        EXPECT_EQ(k, now.size());
      }
}

TEST(Augment, SegLabelsFollowTheBoxes) {
  const BevGrid g = BevGrid::square(25.6, 64);
  TrainingSample s = two_agent_sample(g);
  augment_sample(s, {true, deg_to_rad(30.0), 1.05}, g);
  // Vehicle cells after resampling against the vehicle cells of the moved boxes.
  const std::vector<std::uint8_t> want = synth::scene_labels(s.gt_boxes, g, 0.0);
  int both = 0, either = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    const bool a = s.seg_labels[i] == kSegVehicle, b = want[i] == kSegVehicle;
    both += a && b;
    either += a || b;
  }
  ASSERT_GT(either, 0);
  EXPECT_GT(static_cast<double>(both) / either, 0.8) << both << " / " << either;
  // Road cells came from the rotated road strip, background from outside: labels only
  // move, none is invented.
  for (std::uint8_t v : s.seg_labels) EXPECT_LT(v, kSegClasses);
}

TEST(Augment, PointsFromOutsideTheGridAndBoxesLeavingItAreDropped) {
  const BevGrid g = BevGrid::square(25.6, 64);
  TrainingSample s;
  s.ego_cloud.push_back(12.0f, 12.0f, -1.9f, 0.5f, SemanticLabel::kRoad, kNoInstance, 0);
  s.ego_cloud.push_back(13.0f, 0.0f, -1.9f, 0.5f, SemanticLabel::kRoad, kNoInstance, 0);
  s.gt_boxes = {car(12.0, 0.0, 0.0), car(1.0, 0.0, 0.0)};
  // 45 deg: the corner point (inside) stays in the sample though it leaves the grid
  // (voxelize ignores it), the point beyond the grid is dropped; the box at x 12 m
  // goes to (8.9, 8.9) and stays.
  augment_sample(s, {false, deg_to_rad(45.0), 1.05}, g);
  ASSERT_EQ(s.ego_cloud.size(), 1u);
  EXPECT_NEAR(s.ego_cloud.x[0], 0.0, 1e-4);
  EXPECT_EQ(s.gt_boxes.size(), 2u);
  // 45 deg more: that box's centre goes to (0, 13.2 m), outside the 12.8 m grid.
  augment_sample(s, {false, deg_to_rad(45.0), 1.05}, g);
  ASSERT_EQ(s.gt_boxes.size(), 1u);
  EXPECT_NEAR(s.gt_boxes[0].yaw_rad, kPi / 2, 1e-9);
}

TEST(Augment, IdentityWhenDisabled) {
  const BevGrid g = BevGrid::square(25.6, 64);
  TrainConfig cfg;
  cfg.augment = false;
  const Similarity2 t = draw_augmentation(cfg, 3, 17);
  EXPECT_TRUE(t.identity());
  const TrainingSample before = two_agent_sample(g);
  TrainingSample s = before;
  augment_sample(s, t, g);
  EXPECT_EQ(s.ego_cloud.x, before.ego_cloud.x);
  EXPECT_EQ(s.partner_clouds[0].y, before.partner_clouds[0].y);
  EXPECT_EQ(s.partner_poses[0].yaw_rad, before.partner_poses[0].yaw_rad);
  EXPECT_EQ(s.gt_boxes[2].yaw_rad, before.gt_boxes[2].yaw_rad);
  EXPECT_EQ(s.seg_labels, before.seg_labels);
}

TEST(Augment, DrawsAreDeterministicPerSeedEpochAndSampleAndCoverTheRanges) {
  TrainConfig cfg;
  const auto same = [](const Similarity2& a, const Similarity2& b) {
    return a.flip == b.flip && a.yaw_rad == b.yaw_rad && a.scale == b.scale;
  };
  EXPECT_TRUE(same(draw_augmentation(cfg, 2, 5), draw_augmentation(cfg, 2, 5)));
  EXPECT_FALSE(same(draw_augmentation(cfg, 2, 5), draw_augmentation(cfg, 2, 6)));
  EXPECT_FALSE(same(draw_augmentation(cfg, 2, 5), draw_augmentation(cfg, 3, 5)));
  TrainConfig other = cfg;
  other.seed = 7;
  EXPECT_FALSE(same(draw_augmentation(cfg, 2, 5), draw_augmentation(other, 2, 5)));
  int flips = 0;
  double max_yaw = 0, lo = 2, hi = 0;
  for (int i = 0; i < 400; ++i) {
    const Similarity2 t = draw_augmentation(cfg, 1, static_cast<std::uint64_t>(i));
    flips += t.flip;
    max_yaw = std::max(max_yaw, std::abs(t.yaw_rad));
    lo = std::min(lo, t.scale), hi = std::max(hi, t.scale);
  }
  EXPECT_GT(flips, 150);
  EXPECT_LT(flips, 250);
  EXPECT_LE(max_yaw, deg_to_rad(45.0));
  EXPECT_GT(max_yaw, deg_to_rad(40.0));
  EXPECT_GE(lo, 0.95);
  EXPECT_LE(hi, 1.05);
  EXPECT_LT(lo, 0.96);
  EXPECT_GT(hi, 1.04);
}
