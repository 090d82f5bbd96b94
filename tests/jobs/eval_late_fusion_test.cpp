// Late fusion's geometry with hand-built poses and the real transforms: a car that only
// the partner sees lands on that car in the ego frame, and the partner's box of the ego
// itself lands on the ego's own footprint, which core_model::drop_boxes_on_own_body removes (the
// scene GT excludes the ego, so that box is a false positive in every partnered frame).
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/core_model/config.hpp"
#include "coopsim/core_model/model.hpp"
#include "coopsim/dataset/frame_record.hpp"
#include "coopsim/jobs/eval_model_method.hpp"

using namespace coopsim;

namespace {

dataset::ObjectRecord vehicle(std::int64_t id, double x, double y, double yaw_deg, double z = 0.3) {
  dataset::ObjectRecord o;
  o.id = id;
  o.box.pose = Pose{x, y, z, deg_to_rad(yaw_deg)};
  o.box.length_m = 4.5;
  o.box.width_m = 1.8;
  o.box.height_m = 1.5;
  o.visible_points = 50;
  return o;
}

// Lidar poses 1.9 m above the ground under each CAV; ego and partner at different
// headings and heights (a slope), so every term of the transform matters.
const Pose kEgoLidar{100.0, 50.0, 2.2, deg_to_rad(30.0)};
const Pose kPartnerLidar{130.0, 72.0, 2.9, deg_to_rad(-65.0)};

}  // namespace

TEST(EvalLateFusion, PartnerOnlyCarLandsOnTheCarInTheEgoFrame) {
  const dataset::ObjectRecord car = vehicle(7, 150.0, 95.0, 12.0, 1.0);
  // What the partner detects: the car in the partner's lidar frame (a perfect detector).
  BevBox seen = dataset::to_ego_box(car, kPartnerLidar);
  seen.score = 0.9;
  const core_model::DetectionConfig d;
  const std::vector<BevBox> fused =
      core_model::late_fuse(kEgoLidar, {}, {{kPartnerLidar, {seen}}}, d);
  ASSERT_EQ(fused.size(), 1u);
  const BevBox want = dataset::to_ego_box(car, kEgoLidar);
  EXPECT_NEAR(fused[0].x_m, want.x_m, 1e-9);
  EXPECT_NEAR(fused[0].y_m, want.y_m, 1e-9);
  EXPECT_NEAR(fused[0].z_m, want.z_m, 1e-9);
  EXPECT_NEAR(std::remainder(fused[0].yaw_rad - want.yaw_rad, 2 * kPi), 0.0, 1e-9);
  EXPECT_GT(bev_iou(fused[0], want), 0.999);
  EXPECT_DOUBLE_EQ(fused[0].score, 0.9);
  // The ego's own box of the same car and the partner's: one survives NMS.
  BevBox own = want;
  own.score = 0.5;
  own.x_m += 0.2;
  EXPECT_EQ(core_model::late_fuse(kEgoLidar, {own}, {{kPartnerLidar, {seen}}}, d).size(), 1u);
}

TEST(EvalLateFusion, PartnersBoxOfTheEgoIsDroppedAsTheEgosOwnBody) {
  server::EvalFrame f;
  f.ego.cav_id = 3;
  f.ego.lidar_pose = kEgoLidar;
  f.ego.ego_pose = Pose{kEgoLidar.x_m, kEgoLidar.y_m, 0.3, kEgoLidar.yaw_rad};
  dataset::FrameRecord partner;
  partner.cav_id = 4;
  partner.lidar_pose = kPartnerLidar;
  const dataset::ObjectRecord ego_as_seen = vehicle(3, kEgoLidar.x_m, kEgoLidar.y_m, 30.0);
  const dataset::ObjectRecord car = vehicle(7, 150.0, 95.0, 12.0, 1.0);
  partner.objects = {ego_as_seen, car};
  f.others.push_back(partner);

  BevBox of_ego = dataset::to_ego_box(ego_as_seen, kPartnerLidar);
  BevBox of_car = dataset::to_ego_box(car, kPartnerLidar);
  of_ego.score = of_car.score = 0.9;
  std::vector<BevBox> fused = core_model::late_fuse(
      kEgoLidar, {}, {{kPartnerLidar, {of_ego, of_car}}}, core_model::DetectionConfig{});
  ASSERT_EQ(fused.size(), 2u);
  // The partner's box of the ego sits on the ego's origin (lidar above the box centre).
  const auto own = jobs::own_footprint(f);
  ASSERT_TRUE(own.has_value());
  EXPECT_NEAR(own->x_m, 0.0, 1e-9);
  EXPECT_NEAR(own->y_m, 0.0, 1e-9);
  EXPECT_EQ(core_model::drop_boxes_on_own_body(fused, *own, 0.15), 1u);
  ASSERT_EQ(fused.size(), 1u);
  EXPECT_GT(bev_iou(fused[0], dataset::to_ego_box(car, kEgoLidar)), 0.999) << "the car stays";
  // Nobody lists the ego: no footprint, nothing dropped.
  f.others[0].objects = {car};
  EXPECT_FALSE(jobs::own_footprint(f).has_value());
}
