// LidarFrameCaster: two vehicles on open terrain, 10 m apart in a row; visibility
// counts are exactly the points of the cast sensors on each vehicle, and the points
// lie on the other vehicle's box where geometry puts them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coopsim/agent/lidar_frame.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"

namespace coopsim::agent {
namespace {

sim_bridge::VehicleState car(const std::string& id, double x_m, double y_m) {
  sim_bridge::VehicleState v;
  v.id = id;
  v.is_cav = true;
  v.box.pose.x_m = x_m;
  v.box.pose.y_m = y_m;
  v.box.length_m = 4.5;
  v.box.width_m = 1.8;
  v.box.height_m = 1.5;
  return v;
}

class LidarFrameVisibility : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto m = sim_bridge::load_scenario(std::string(COOPSIM_SOURCE_DIR) +
                                             "/scenarios/urban_grid/scenario.yaml");
    world_ = new sim_bridge::StaticWorld(sim_bridge::static_world_from_sumocfg(m.sumocfg_path));
  }
  static void TearDownTestSuite() { delete world_; }
  static sim_bridge::StaticWorld* world_;
};
sim_bridge::StaticWorld* LidarFrameVisibility::world_ = nullptr;

TEST_F(LidarFrameVisibility, CountsArePointsOnEachVehicle) {
  // 150 m east of everything: only terrain around (the terrain plane reaches 200 m).
  const auto b = world_->bounds();
  const double x0 = b.xmax_m + 150.0, y0 = 0.5 * (b.ymin_m + b.ymax_m);
  sim_bridge::WorldState w;
  w.step = 7;
  w.vehicles = {car("a", x0, y0), car("b", x0 + 10.0, y0)};
  LidarFrameCaster caster(*world_, raycast::LidarConfig{}, 5);
  caster.observe(w);

  const LidarFrame only_a = caster.cast(w, {0});
  ASSERT_EQ(only_a.clouds.size(), 1u);
  const PointCloud& c = only_a.clouds[0];
  std::int64_t on_b = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_NE(c.instance[i], 0) << "a sees itself";
    if (c.instance[i] != 1) continue;
    ++on_b;
    // On b's box in a's sensor frame (mount 1.9 m up at a's centre), noise 0.02 m.
    EXPECT_GT(c.x[i], 10.0 - 2.25 - 0.1);
    EXPECT_LT(c.x[i], 10.0 + 2.25 + 0.1);
    EXPECT_LT(std::abs(c.y[i]), 0.9 + 0.1);
    EXPECT_LT(c.z[i], 1.5 - 1.9 + 0.1);
    EXPECT_GT(c.z[i], -1.9 - 0.1);
  }
  EXPECT_GT(on_b, 100);  // a 1.8 m wide rear face at 7.75 m: hundreds of beams
  EXPECT_EQ(only_a.visible(1), on_b);
  EXPECT_EQ(only_a.visible(0), 0);  // nobody else casts: a is invisible

  const LidarFrame both = caster.cast(w, {0, 1});
  std::int64_t on_a = 0;
  for (auto inst : both.clouds[1].instance) on_a += inst == 0;
  EXPECT_GT(on_a, 100);
  EXPECT_EQ(both.visible(0), on_a);
  EXPECT_EQ(both.visible(1), on_b);  // same seed for a at the same step: same cloud
  EXPECT_EQ(both.clouds[0].x, only_a.clouds[0].x);
}

// Seen from behind, a box shows its rear face up to its full height; raycast's car
// shape only up to its body (55% of the height: the cabin starts 20% before the rear).
TEST_F(LidarFrameVisibility, CarShapeLowersTheRearFace) {
  const auto b = world_->bounds();
  const double x0 = b.xmax_m + 150.0, y0 = 0.5 * (b.ymin_m + b.ymax_m);
  sim_bridge::WorldState w;
  w.step = 3;
  w.vehicles = {car("a", x0, y0), car("b", x0 + 10.0, y0)};
  const double rear_x = 10.0 - 2.25, body_top_z = 0.55 * 1.5 - 1.9;  // a's sensor frame
  double top_z[2] = {-10.0, -10.0};
  for (const auto shape : {raycast::VehicleShape::kBox, raycast::VehicleShape::kCar}) {
    LidarFrameCaster caster(*world_, raycast::LidarConfig{}, 5, shape);
    const LidarFrame f = caster.cast(w, {0});
    double& top = top_z[static_cast<int>(shape)];
    for (std::size_t i = 0; i < f.clouds[0].size(); ++i) {
      if (f.clouds[0].instance[i] == 1 && f.clouds[0].x[i] < rear_x + 0.1) {
        top = std::max(top, static_cast<double>(f.clouds[0].z[i]));
      }
    }
  }
  EXPECT_GT(top_z[0], body_top_z + 0.3);  // box: rear face well above the body line
  EXPECT_LT(top_z[1], body_top_z + 0.05);
  EXPECT_GT(top_z[1], body_top_z - 0.3);  // car: its rear face ends at the body top
  EXPECT_THROW(parse_vehicle_shape("boat", "--vehicle-shape"), UsageError);
  EXPECT_EQ(parse_vehicle_shape("car", "x"), raycast::VehicleShape::kCar);
}

TEST_F(LidarFrameVisibility, LidarPoseAddsTheMount) {
  raycast::LidarConfig cfg;
  cfg.mount_x_m = 1.0;
  VehicleBox box;
  box.pose.x_m = 3.0;
  box.pose.yaw_rad = kPi / 2;  // facing north: forward mount goes to +y
  const Pose p = sensor_pose(box, cfg);
  EXPECT_NEAR(p.x_m, 3.0, 1e-12);
  EXPECT_NEAR(p.y_m, 1.0, 1e-12);
  EXPECT_NEAR(p.z_m, 1.9, 1e-12);
  EXPECT_NEAR(p.yaw_rad, kPi / 2, 1e-12);
}

}  // namespace
}  // namespace coopsim::agent
