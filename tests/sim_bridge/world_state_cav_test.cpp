// CAV selection: explicit ids, first N to depart, and a seeded penetration rate that
// depends on (id, seed) only; then the selection as SimBridge applies it with SUMO.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "bridge_test_util.hpp"
#include "coopsim/sim_bridge/cav_selection.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"

namespace coopsim::sim_bridge {
namespace {

std::vector<std::string> ids(int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back("veh" + std::to_string(i));
  return out;
}

std::vector<std::string> select(CavSelection sel, const std::vector<std::string>& order) {
  CavSelector s(std::move(sel));
  std::vector<std::string> out;
  for (const auto& id : order) {
    if (s.on_departure(id)) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(CavSelection, ExplicitIds) {
  CavSelection sel;
  sel.mode = CavMode::kIds;
  sel.ids = {"veh3", "veh7", "not_in_run"};
  EXPECT_EQ(select(sel, ids(10)), (std::vector<std::string>{"veh3", "veh7"}));
}

TEST(CavSelection, FirstNToDepart) {
  CavSelection sel;
  sel.mode = CavMode::kCount;
  sel.count = 3;
  auto order = ids(10);
  std::reverse(order.begin(), order.end());
  EXPECT_EQ(select(sel, order), (std::vector<std::string>{"veh7", "veh8", "veh9"}));
  sel.count = 0;
  EXPECT_TRUE(select(sel, order).empty());
}

TEST(CavSelection, RateIsDeterministicAndOrderFree) {
  CavSelection sel;
  sel.mode = CavMode::kRate;
  sel.rate = 0.3;
  sel.seed = 7;
  const auto forward = ids(10000);
  auto shuffled = forward;
  std::reverse(shuffled.begin(), shuffled.end());
  std::rotate(shuffled.begin(), shuffled.begin() + 1234, shuffled.end());
  const auto a = select(sel, forward);
  EXPECT_EQ(a, select(sel, shuffled));  // hash of (id, seed), not call order
  EXPECT_EQ(a, select(sel, forward));   // and the same in every run
  // 10000 Bernoulli(0.3) draws: sd = sqrt(10000 * 0.3 * 0.7) = 46; allow 5 sd.
  EXPECT_NEAR(static_cast<double>(a.size()), 3000.0, 230.0);
  sel.seed = 8;
  const auto b = select(sel, forward);
  EXPECT_NE(a, b);
  // Two independent 30 % sets overlap in about 9 % of ids (900 +- 5 sd of ~29).
  std::vector<std::string> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  EXPECT_NEAR(static_cast<double>(both.size()), 900.0, 150.0);
  sel.rate = 1.0;
  EXPECT_EQ(select(sel, forward).size(), 10000u);
  sel.rate = 0.0;
  EXPECT_TRUE(select(sel, forward).empty());
}

TEST(CavSelection, HashIsUnitInterval) {
  for (const auto& id : ids(1000)) {
    const double u = cav_hash_unit(id, 42);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    EXPECT_EQ(u, cav_hash_unit(id, 42));
  }
}

TEST(CavSelection, NearestPicksTheAnchorAndItsNeighboursOnce) {
  CavSelection sel;
  sel.mode = CavMode::kNearest;
  sel.count = 3;
  sel.anchor = "b";
  sel.at_step = 5;
  CavSelector s(sel);
  for (const char* id : {"a", "b", "c", "d", "e"}) EXPECT_FALSE(s.on_departure(id));
  const std::vector<std::string> on_road = {"a", "b", "c", "d", "e"};
  //                 a: 40 m   b: anchor  c: 10 m   d: 10 m (tie with c: by id)  e: 5 m
  const std::vector<Vec2> at = {{40, 0}, {0, 0}, {0, 10}, {-10, 0}, {3, 4}};
  EXPECT_TRUE(s.pick_nearest(4, on_road, at).empty()) << "before at_step";
  EXPECT_TRUE(s.picks_later());
  EXPECT_EQ(s.pick_nearest(5, on_road, at), (std::vector<std::string>{"b", "e", "c"}));
  EXPECT_FALSE(s.picks_later());
  EXPECT_EQ(s.selected(), 3);
  EXPECT_TRUE(s.pick_nearest(6, on_road, at).empty()) << "picked once";
}

TEST(CavSelection, NearestWaitsForTheAnchorAndDefaultsToTheFirstDeparture) {
  CavSelection sel;
  sel.mode = CavMode::kNearest;
  sel.count = 2;
  sel.at_step = 1;
  CavSelector s(sel);
  s.on_departure("first");
  s.on_departure("second");
  EXPECT_TRUE(s.pick_nearest(3, {"second"}, {{0, 0}}).empty()) << "anchor not on the road";
  EXPECT_EQ(s.pick_nearest(4, {"second", "first", "far"}, {{1, 0}, {0, 0}, {500, 0}}),
            (std::vector<std::string>{"first", "second"}));
}

TEST(CavSelection, BridgePicksTheNearestGroupFromTheManifest) {
  // pose.sumocfg: v0..v4 depart every 2 s along one road. At step 50 (5 s) v0, v1, v2
  // are on the road; the group of 2 around v1 is v1 and whichever of v0/v2 is nearer.
  ScenarioManifest m = load_scenario(testing::scenario_path("pose.sumocfg"));
  m.cavs.mode = CavMode::kNearest;
  m.cavs.count = 2;
  m.cavs.anchor = "v1";
  m.cavs.at_step = 50;
  SimBridgeOptions o;
  o.closed_loop = true;
  SimBridge bridge(m, o);
  for (int i = 0; i < 49; ++i) bridge.step();
  EXPECT_EQ(bridge.stats().cavs, 0);
  const WorldState& w = bridge.step();
  ASSERT_EQ(bridge.stats().cavs, 2);
  const VehicleState* v1 = w.find("v1");
  ASSERT_TRUE(v1 && v1->is_cav);
  int cavs = 0;
  double nearest_other_m = 1e9, cav_other_m = -1;
  for (const VehicleState& v : w.vehicles) {
    cavs += v.is_cav ? 1 : 0;
    if (v.id == "v1") continue;
    const double d =
        std::hypot(v.box.pose.x_m - v1->box.pose.x_m, v.box.pose.y_m - v1->box.pose.y_m);
    nearest_other_m = std::min(nearest_other_m, d);
    if (v.is_cav) cav_other_m = d;
  }
  EXPECT_EQ(cavs, 2);
  EXPECT_DOUBLE_EQ(cav_other_m, nearest_other_m);
  bridge.set_cav_speed("v1", 1.0);  // handed to coopsim when picked
}

TEST(CavSelection, BridgeMarksCavsFromTheManifest) {
  // pose.yaml: CAVs v1 and v3.
  SimBridge bridge(load_scenario(testing::scenario_path("pose.yaml")), SimBridgeOptions{});
  for (int i = 0; i < 100; ++i) bridge.step();
  ASSERT_EQ(bridge.world().vehicles.size(), 5u);
  for (const VehicleState& v : bridge.world().vehicles) {
    EXPECT_EQ(v.is_cav, v.id == "v1" || v.id == "v3") << v.id;
    EXPECT_EQ(bridge.is_cav(v.id), v.is_cav);
  }
  EXPECT_EQ(bridge.stats().cavs, 2);
}

TEST(CavSelection, ClosedLoopHandsCavsToCoopsim) {
  // With speed mode 0 a CAV obeys setSpeed instantly, ignoring its accel limit:
  // proof that setSpeedMode reached SUMO at first sight.
  SimBridgeOptions opts;
  opts.closed_loop = true;
  opts.cav_speed_mode = 0;
  SimBridge bridge(testing::manifest_with_cavs("pose.sumocfg", {"v0"}), opts);
  for (int i = 0; i < 5; ++i) bridge.step();
  bridge.set_cav_speed("v0", 2.0);
  EXPECT_DOUBLE_EQ(bridge.step().find("v0")->speed_mps, 2.0);  // 20 -> 2 in one step
}

}  // namespace
}  // namespace coopsim::sim_bridge
