// The sim_bridge -> raycast adapter: every surface, marking and building carried over,
// and instance ids stable in first-seen order.
#include <gtest/gtest.h>

#include "coopsim/agent/world_scene.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"

namespace coopsim::agent {
namespace {

sim_bridge::VehicleState vehicle(const std::string& id, double x_m) {
  sim_bridge::VehicleState v;
  v.id = id;
  v.box.pose.x_m = x_m;
  v.box.length_m = 4.5;
  v.box.width_m = 1.8;
  v.box.height_m = 1.5;
  return v;
}

TEST(WorldSceneAdapter, CarriesEverySurfaceMarkingAndBuilding) {
  const auto manifest = sim_bridge::load_scenario(std::string(COOPSIM_SOURCE_DIR) +
                                                  "/scenarios/urban_grid/scenario.yaml");
  const auto world = sim_bridge::static_world_from_sumocfg(manifest.sumocfg_path);
  const raycast::StaticWorld scene = to_scene_input(world);
  ASSERT_GT(world.road.size(), 0u);
  ASSERT_GT(world.buildings.size(), 0u);
  ASSERT_EQ(scene.ground.size(), world.road.size());
  for (std::size_t i = 0; i < scene.ground.size(); ++i) {
    EXPECT_EQ(scene.ground[i].label, SemanticLabel::kRoad);
    EXPECT_EQ(scene.ground[i].outline.size(), world.road[i].outline.size());
  }
  EXPECT_EQ(scene.marking_polygons.size(), world.marking_polygons().size());
  ASSERT_EQ(scene.buildings.size(), world.buildings.size());  // all have a height here
  for (std::size_t i = 0; i < scene.buildings.size(); ++i) {
    EXPECT_DOUBLE_EQ(scene.buildings[i].height_m, world.buildings[i].height_m);
  }
  EXPECT_TRUE(scene.terrain.enabled);
}

TEST(WorldSceneAdapter, InstanceIdsAreFirstSeenOrderAndStable) {
  InstanceIds ids;
  sim_bridge::WorldState w1;
  w1.vehicles = {vehicle("b", 0.0), vehicle("a", 10.0)};
  sim_bridge::WorldState w2;
  w2.vehicles = {vehicle("c", 0.0), vehicle("a", 11.0)};  // b left, c entered
  ids.observe(w1);
  const auto inst = vehicle_instances(w2, ids);
  ASSERT_EQ(inst.size(), 2u);
  EXPECT_EQ(inst[0].instance_id, 2);  // c: third vehicle ever seen
  EXPECT_EQ(inst[1].instance_id, 1);  // a: unchanged
  EXPECT_DOUBLE_EQ(inst[1].box.pose.x_m, 11.0);
  EXPECT_DOUBLE_EQ(inst[1].box.length_m, 4.5);
  EXPECT_EQ(ids.find("b"), 0);
  EXPECT_EQ(ids.find("nobody"), -1);
  EXPECT_EQ(ids.size(), 3u);
}

}  // namespace
}  // namespace coopsim::agent
