// Pose conversion: analytic cases, then SUMO's own values on a straight uphill lane
// and on a 60 m radius curve, checked against the lane shapes in the .net.xml.
#include <gtest/gtest.h>

#include <cmath>

#include "bridge_test_util.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "coopsim/sim_bridge/sumo_frames.hpp"
#include "coopsim/sim_bridge/traci_client.hpp"
#include "coopsim/sim_bridge/traci_constants.hpp"

namespace coopsim::sim_bridge {
namespace {

using testing::lane_shape;

TEST(SumoFrames, AngleToYaw) {
  EXPECT_NEAR(sumo_angle_to_yaw_rad(0.0), kPi / 2, 1e-12);     // north
  EXPECT_NEAR(sumo_angle_to_yaw_rad(90.0), 0.0, 1e-12);        // east
  EXPECT_NEAR(sumo_angle_to_yaw_rad(180.0), -kPi / 2, 1e-12);  // south
  EXPECT_NEAR(sumo_angle_to_yaw_rad(270.0), kPi, 1e-12);       // west, wrapped into (-pi, pi]
  EXPECT_NEAR(sumo_angle_to_yaw_rad(45.0), kPi / 4, 1e-12);
  EXPECT_NEAR(yaw_rad_to_sumo_angle(sumo_angle_to_yaw_rad(123.0)), 123.0, 1e-9);
}

TEST(SumoFrames, FrontBumperToCentre) {
  // Heading north-east (SUMO 45 deg), flat: centre 2.5 m back along (1, 1)/sqrt(2).
  const Pose p = sumo_front_to_centre({10.0, 20.0, 1.0}, 45.0, 0.0, 5.0);
  EXPECT_NEAR(p.x_m, 10.0 - 2.5 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p.y_m, 20.0 - 2.5 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(p.z_m, 1.0, 1e-12);
  // Heading east up a 30 degree slope: back 2.5 cos30 in x, 2.5 sin30 down in z.
  const Pose q = sumo_front_to_centre({0.0, 0.0, 5.0}, 90.0, 30.0, 5.0);
  EXPECT_NEAR(q.x_m, -2.5 * std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(q.y_m, 0.0, 1e-12);
  EXPECT_NEAR(q.z_m, 5.0 - 1.25, 1e-12);
  EXPECT_NEAR(q.pitch_rad, kPi / 6, 1e-12);
}

class SumoPoseTest : public ::testing::Test {
 protected:
  SimBridge bridge{load_scenario(testing::scenario_path("pose.sumocfg")),
                   testing::socket_options()};
};

TEST_F(SumoPoseTest, StraightUphillLane) {
  const auto shape = lane_shape("straight_0");
  ASSERT_EQ(shape.size(), 2u);
  const double dx = shape[1].x - shape[0].x, dy = shape[1].y - shape[0].y;
  const double lane_yaw = std::atan2(dy, dx);
  const double lane_pitch = std::atan2(shape[1].z - shape[0].z, std::hypot(dx, dy));
  int checked = 0;
  for (int i = 0; i < 150; ++i) {
    const WorldState& w = bridge.step();
    const VehicleState* v = w.find("v0");
    if (v == nullptr || v->lane_id != "straight_0") continue;
    const double lane_pos_m =
        bridge.client().get_vehicle("v0", traci::kVarLanePosition).as_double();
    if (lane_pos_m < v->box.length_m) continue;
    const Pose& p = v->box.pose;
    EXPECT_NEAR(p.yaw_rad, lane_yaw, 1e-4);
    EXPECT_NEAR(p.pitch_rad, lane_pitch, 1e-4);
    // The centre lies on the lane line, (lane position - length/2) from its start in 3D.
    EXPECT_LT(testing::distance_to_polyline_m(shape, p.x_m, p.y_m), 1e-3);
    const double along =
        std::sqrt(std::pow(p.x_m - shape[0].x, 2) + std::pow(p.y_m - shape[0].y, 2) +
                  std::pow(p.z_m - shape[0].z, 2));
    // netconvert rounds shapes to 0.01 m, SUMO scales positions to the lane's stated
    // length: allow 1e-5 relative.
    EXPECT_NEAR(along, lane_pos_m - v->box.length_m / 2, 1e-3 + 1e-5 * along);
    // And equals SUMO's front position minus length/2 along the heading.
    const Vec3 front = bridge.client().get_vehicle("v0", traci::kVarPosition3D).as_position3d();
    EXPECT_NEAR(p.x_m, front.x - 2.5 * std::cos(lane_yaw) * std::cos(lane_pitch), 1e-3);
    EXPECT_NEAR(p.y_m, front.y - 2.5 * std::sin(lane_yaw) * std::cos(lane_pitch), 1e-3);
    EXPECT_NEAR(p.z_m, front.z - 2.5 * std::sin(lane_pitch), 1e-3);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST_F(SumoPoseTest, CurvedLane) {
  const auto shape = lane_shape("curve_0");
  ASSERT_GT(shape.size(), 20u);
  int checked = 0;
  for (int i = 0; i < 400 && checked < 100; ++i) {
    const WorldState& w = bridge.step();
    for (const VehicleState& v : w.vehicles) {
      if (v.lane_id != "curve_0") continue;
      const double lane_pos_m =
          bridge.client().get_vehicle(v.id, traci::kVarLanePosition).as_double();
      if (lane_pos_m < v.box.length_m) continue;  // back still on the junction
      const Pose& p = v.box.pose;
      const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
      const double half = v.box.length_m / 2;
      // SUMO's front bumper and the back we derive both lie on the lane centreline;
      // the centre (chord midpoint) sits inside the arc by at most the sagitta
      // R - sqrt(R^2 - (L/2)^2) = 0.052 m for R = 60 m, L = 5 m.
      EXPECT_LT(testing::distance_to_polyline_m(shape, p.x_m + half * c, p.y_m + half * s), 0.02);
      EXPECT_LT(testing::distance_to_polyline_m(shape, p.x_m - half * c, p.y_m - half * s), 0.02);
      EXPECT_LT(testing::distance_to_polyline_m(shape, p.x_m, p.y_m), 0.07);
      // Heading = the lane direction at the centre, within half a shape segment's
      // turn (90 deg / 30 segments / 2 = 1.5 deg).
      const double lane_yaw = testing::polyline_heading_rad(shape, p.x_m, p.y_m);
      EXPECT_LT(std::fabs(wrap_angle_rad(p.yaw_rad - lane_yaw)), deg_to_rad(2.0));
      ++checked;
    }
  }
  EXPECT_GE(checked, 100);
}

}  // namespace
}  // namespace coopsim::sim_bridge
