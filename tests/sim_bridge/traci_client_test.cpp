// The TraCI client against the real `sumo`: version, subscriptions against
// per-vehicle gets, speed control within the vehicle's limits, SUMO's collision list.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "bridge_test_util.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "coopsim/sim_bridge/sumo_frames.hpp"
#include "coopsim/sim_bridge/sumo_process.hpp"
#include "coopsim/sim_bridge/traci_client.hpp"
#include "coopsim/sim_bridge/traci_constants.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge {
namespace {

using namespace traci;

// 3D: the road climbs, so the 2D distance would understate the gap.
double centre_distance_m(const VehicleState& a, const VehicleState& b) {
  const Pose &p = a.box.pose, &q = b.box.pose;
  return std::sqrt(std::pow(p.x_m - q.x_m, 2) + std::pow(p.y_m - q.y_m, 2) +
                   std::pow(p.z_m - q.z_m, 2));
}

TEST(TraciClient, VersionIsApi20) {
  SimBridge bridge(load_scenario(testing::scenario_path("pose.sumocfg")),
                   testing::socket_options());
  EXPECT_EQ(bridge.client().version().api_version, 20);
  EXPECT_NE(bridge.client().version().identifier.find("SUMO 1.15"), std::string::npos)
      << bridge.client().version().identifier;
  const VersionInfo again = bridge.client().get_version();
  EXPECT_EQ(again.api_version, 20);
}

// Both ways of getting type and size: read once at departure, or subscribed.
class SubscriptionsVsGets : public ::testing::TestWithParam<bool> {};

TEST_P(SubscriptionsVsGets, SubscriptionsEqualPerVehicleGets) {
  SimBridgeOptions opts = testing::socket_options();
  opts.static_attributes_once = GetParam();
  SimBridge bridge(testing::manifest_with_cavs("pose.sumocfg", {"v2"}), opts);
  TraciClient& c = bridge.client();
  int compared = 0;
  std::size_t max_vehicles = 0;
  for (int i = 0; i < 120; ++i) {
    const WorldState& w = bridge.step();
    EXPECT_NEAR(w.sim_time_s, 0.1 * (i + 1), 1e-9);
    EXPECT_NEAR(c.get_simulation(kVarTime).as_double(), w.sim_time_s, 1e-12);
    max_vehicles = std::max(max_vehicles, w.vehicles.size());
    for (const VehicleState& v : w.vehicles) {
      const Vec3 front = c.get_vehicle(v.id, kVarPosition3D).as_position3d();
      const double angle = c.get_vehicle(v.id, kVarAngle).as_double();
      const double slope = c.get_vehicle(v.id, kVarSlope).as_double();
      const double length = c.get_vehicle(v.id, kVarLength).as_double();
      const Pose p = sumo_front_to_centre(front, angle, slope, length);
      EXPECT_DOUBLE_EQ(v.box.pose.x_m, p.x_m);
      EXPECT_DOUBLE_EQ(v.box.pose.y_m, p.y_m);
      EXPECT_DOUBLE_EQ(v.box.pose.z_m, p.z_m);
      EXPECT_DOUBLE_EQ(v.box.pose.yaw_rad, p.yaw_rad);
      EXPECT_DOUBLE_EQ(v.box.pose.pitch_rad, p.pitch_rad);
      EXPECT_DOUBLE_EQ(v.speed_mps, c.get_vehicle(v.id, kVarSpeed).as_double());
      EXPECT_DOUBLE_EQ(v.box.length_m, 5.0);
      EXPECT_DOUBLE_EQ(v.box.width_m, c.get_vehicle(v.id, kVarWidth).as_double());
      EXPECT_DOUBLE_EQ(v.box.height_m, c.get_vehicle(v.id, kVarHeight).as_double());
      EXPECT_DOUBLE_EQ(v.box.width_m, 1.8);
      EXPECT_DOUBLE_EQ(v.box.height_m, 1.5);
      EXPECT_EQ(v.type_id, c.get_vehicle(v.id, kVarType).as_string());
      EXPECT_EQ(v.type_id, "car");
      EXPECT_EQ(v.lane_id, c.get_vehicle(v.id, kVarLaneId).as_string());
      EXPECT_EQ(v.is_cav, v.id == "v2");
      ++compared;
    }
  }
  // Departures at 0, 2, 4, 6, 8 s: all five are on the road by 12 s.
  EXPECT_EQ(max_vehicles, 5u);
  // Vehicle k departs at 2k s and is in the world from t = 2k + 0.1 s to 12 s.
  EXPECT_EQ(compared, 120 + 100 + 80 + 60 + 40);
  EXPECT_EQ(bridge.stats().vehicles_seen, 5);
  EXPECT_EQ(bridge.stats().cavs, 1);
}

INSTANTIATE_TEST_SUITE_P(StaticOnceOrSubscribed, SubscriptionsVsGets, ::testing::Bool());

TEST(TraciClient, SetSpeedReachedWithinDecelLimit) {
  SimBridge bridge(testing::manifest_with_cavs("pose.sumocfg", {"v0"}), testing::socket_options());
  for (int i = 0; i < 20; ++i) bridge.step();
  ASSERT_NE(bridge.world().find("v0"), nullptr);
  ASSERT_DOUBLE_EQ(bridge.world().find("v0")->speed_mps, 20.0);
  bridge.set_cav_speed("v0", 5.0);
  // decel 4.5 m/s^2, 0.1 s steps: at most 0.45 m/s per step, 15 m/s in 34 steps.
  double prev = 20.0;
  int reached_at = -1;
  for (int i = 1; i <= 60; ++i) {
    const double v = bridge.step().find("v0")->speed_mps;
    EXPECT_LE(prev - v, 0.45 + 1e-9) << "step " << i;
    EXPECT_GE(v, 5.0 - 1e-9);
    if (reached_at < 0 && std::fabs(v - 5.0) < 1e-9) reached_at = i;
    prev = v;
  }
  EXPECT_EQ(reached_at, 34);
  // Giving control back (-1) lets it accelerate again, at most accel 2.6 * 0.1 per step.
  bridge.client().set_speed("v0", -1.0);
  const double v1 = bridge.step().find("v0")->speed_mps;
  EXPECT_NEAR(v1 - 5.0, 0.26, 1e-9);
  EXPECT_THROW(bridge.set_cav_speed("v1", 3.0), Error);  // not a CAV
  EXPECT_THROW(bridge.set_cav_speed("v0", std::nan("")), Error);
}

TEST(TraciClient, SlowDownIsCappedByDecel) {
  SimBridge bridge(testing::manifest_with_cavs("pose.sumocfg", {}), testing::socket_options());
  for (int i = 0; i < 20; ++i) bridge.step();
  // slowDown asks for a linear 20 -> 10 m/s over 2 s (0.5 m/s per step); the vehicle's
  // decel of 4.5 m/s^2 caps it at 0.45 m/s per 0.1 s step, so after k steps 20 - 0.45 k.
  bridge.client().slow_down("v0", 10.0, 2.0);
  for (int k = 1; k <= 20; ++k) {
    EXPECT_NEAR(bridge.step().find("v0")->speed_mps, 20.0 - 0.45 * k, 1e-9) << "step " << k;
  }
}

TEST(TraciClient, ErrorStatusFromSumoIsTyped) {
  SimBridge bridge(load_scenario(testing::scenario_path("pose.sumocfg")),
                   testing::socket_options());
  bridge.step();
  try {
    bridge.client().set_speed("no_such_vehicle", 1.0);
    FAIL() << "expected a TraciError";
  } catch (const TraciError& e) {
    EXPECT_EQ(e.command(), "vehicle.set");
    EXPECT_NE(std::string(e.what()).find("no_such_vehicle"), std::string::npos) << e.what();
    EXPECT_FALSE(e.connection_lost());
  }
  bridge.step();  // the connection stays usable after SUMO's error status
}

TEST(TraciClient, ForcedRearEndCollisionIsReported) {
  SimBridgeOptions opts = testing::socket_options();
  opts.closed_loop = true;
  opts.cav_speed_mode = 0;  // no safety checks at all: the follower will hit
  SimBridge bridge(testing::manifest_with_cavs("collision.sumocfg", {"lead", "follow"}), opts);
  bridge.step();
  ASSERT_EQ(bridge.world().vehicles.size(), 2u);
  bridge.set_cav_speed("lead", 0.0);
  bridge.set_cav_speed("follow", 15.0);
  double gap_before_m = -1.0;
  int collision_step = -1;
  for (int i = 0; i < 80 && collision_step < 0; ++i) {
    const WorldState& w = bridge.step();
    if (!w.colliding.empty()) {
      collision_step = i;
      EXPECT_EQ(w.colliding.size(), 2u);
      ASSERT_EQ(w.collisions.size(), 1u);
      EXPECT_EQ(w.collisions[0].collider, "follow");
      EXPECT_EQ(w.collisions[0].victim, "lead");
      EXPECT_EQ(w.collisions[0].lane_id, "straight_0");
      EXPECT_NEAR(w.collisions[0].collider_speed_mps, 15.0, 1e-9);
      EXPECT_NEAR(w.collisions[0].victim_speed_mps, 0.0, 1e-9);
      EXPECT_LE(centre_distance_m(*w.find("lead"), *w.find("follow")) - 5.0, 0.0)
          << "boxes must touch (collisionMinGapFactor 0)";
      break;
    }
    const VehicleState* lead = w.find("lead");
    const VehicleState* follow = w.find("follow");
    ASSERT_TRUE(lead && follow);
    gap_before_m = centre_distance_m(*lead, *follow) - 5.0;
  }
  ASSERT_GE(collision_step, 0) << "no collision reported";
  // The step before the collision had a positive gap the follower closes in one step.
  EXPECT_GT(gap_before_m, 0.0);
  EXPECT_LE(gap_before_m, 1.5 + 1e-6);
  EXPECT_EQ(bridge.stats().collisions, 1);
}

TEST(TraciClient, TwoClientsWithSetOrder) {
  // SUMO with --num-clients 2 advances only when both clients asked for the step;
  // setOrder fixes who is served first. The second client steps in its own thread.
  SumoLaunchOptions launch;
  launch.sumo_binary = default_sumo_binary();
  launch.sumocfg_path = testing::scenario_path("pose.sumocfg");
  launch.num_clients = 2;
  launch.log_path = ::testing::TempDir() + "two_clients_sumo.log";
  SumoProcess sumo(launch);
  std::vector<double> other_times;
  std::thread other([&] {
    TraciConnectOptions copts;
    copts.order = 2;
    TraciClient c("127.0.0.1", sumo.port(), copts);
    for (int i = 0; i < 20; ++i) {
      c.simulation_step();
      other_times.push_back(c.get_simulation(kVarTime).as_double());
    }
    c.close();
  });
  SimBridgeOptions opts = testing::socket_options();
  opts.traci_address = "127.0.0.1:" + std::to_string(sumo.port());
  opts.client_order = 1;
  SimBridge bridge(load_scenario(launch.sumocfg_path), opts);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(bridge.step().sim_time_s, 0.1 * (i + 1), 1e-9);
  bridge.close();
  other.join();
  ASSERT_EQ(other_times.size(), 20u);
  EXPECT_NEAR(other_times.back(), 2.0, 1e-9);
  EXPECT_TRUE(sumo.wait_exit(5.0));
}

}  // namespace
}  // namespace coopsim::sim_bridge
