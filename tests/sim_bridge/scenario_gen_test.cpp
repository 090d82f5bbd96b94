// The generator runs the real netgenerate and randomTrips.py: same seed, same bytes;
// buildings stand off the road; bad options are errors naming the option.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/scenario_gen.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

namespace fs = std::filesystem;
using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ScenarioGenConfig small(const std::string& dir, std::uint64_t seed) {
  ScenarioGenConfig c;
  c.out_dir = (fs::path(COOPSIM_BINARY_DIR) / "test_out" / dir / "gen_grid").string();
  fs::remove_all(c.out_dir);
  c.grid_n = 3;
  c.block_m = 80.0;
  c.duration_steps = 200;
  c.demand_veh_per_hour = 1200.0;
  c.seed = seed;
  return c;
}

}  // namespace

TEST(ScenarioGen, SameSeedGivesIdenticalFiles) {
  const ScenarioGenConfig a = small("gen_a", 7), b = small("gen_b", 7);
  generate_scenario(a);
  generate_scenario(b);
  int files = 0;
  for (const auto& e : fs::directory_iterator(a.out_dir)) {
    const fs::path other = fs::path(b.out_dir) / e.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(slurp(e.path()), slurp(other)) << e.path().filename();
    EXPECT_EQ(slurp(e.path()).find("generated on"), std::string::npos) << e.path().filename();
    ++files;
  }
  // manifest, sumocfg, net, poly, vtypes, cav + fill + traffic trips; no leftover log
  EXPECT_EQ(files, 8);
  // A different seed changes the buildings (heights, shapes, yards).
  ScenarioGenConfig c = a;
  c.seed = 8;
  const auto ba = grid_buildings(a), bc = grid_buildings(c);
  bool differ = ba.size() != bc.size();
  for (size_t i = 0; !differ && i < ba.size(); ++i) differ = ba[i].height_m != bc[i].height_m;
  EXPECT_TRUE(differ);
}

TEST(ScenarioGen, GeneratedScenarioLoadsRunsAndKeepsBuildingsOffTheRoad) {
  const ScenarioGenConfig c = small("gen_d", 3);
  generate_scenario(c);
  const ScenarioManifest m = load_scenario(c.out_dir + "/scenario.yaml");
  EXPECT_EQ(m.duration_steps, 200);
  EXPECT_EQ(m.cavs.ids.size(), 5u);
  const StaticWorld w = static_world_from_sumocfg(m.sumocfg_path);
  EXPECT_EQ(w.net.normal_edge_count(), 24);  // 12 streets of a 3 x 3 grid, both ways
  // 3 x 3 junctions -> 2 x 2 blocks x 4 lots, each either a building or a yard.
  const auto expected = grid_buildings(c);
  EXPECT_EQ(w.buildings.size(), expected.size());
  EXPECT_GE(w.buildings.size(), 10u);
  EXPECT_LE(w.buildings.size(), 16u);
  int non_convex = 0;
  for (const auto& b : w.buildings) {
    EXPECT_GE(b.height_m, c.building_min_m);
    EXPECT_LE(b.height_m, c.building_max_m);
    non_convex += b.outline.size() == 6;
    for (const Vec2& p : b.outline) EXPECT_FALSE(w.on_road(p)) << b.id;
    // The setback: nothing within 3.5 m of a corner is road either.
    for (const Vec2& p : b.outline) {
      for (const Vec2 d : {Vec2{3.5, 0}, Vec2{-3.5, 0}, Vec2{0, 3.5}, Vec2{0, -3.5}}) {
        if (point_in_polygon(b.outline, {p.x + d.x * 0.01, p.y + d.y * 0.01})) continue;  // inward
        EXPECT_FALSE(w.on_road({p.x + d.x, p.y + d.y})) << b.id;
      }
    }
  }
  EXPECT_GE(non_convex, 1) << "some L-shaped buildings";
  const std::string cmd =
      "sumo -c '" + m.sumocfg_path + "' --no-warnings true > '" + c.out_dir + "/../sumo.log' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(ScenarioGen, BadOptionsAreErrorsNamingTheOption) {
  auto expect_bad = [](ScenarioGenConfig c, const std::string& opt) {
    try {
      c.validate();
      ADD_FAILURE() << "accepted bad " << opt;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(opt), std::string::npos) << e.what();
    }
  };
  ScenarioGenConfig c;
  c.out_dir = "x";
  EXPECT_NO_THROW(c.validate());
  ScenarioGenConfig t = c;
  t.grid_n = 1;
  expect_bad(t, "--grid");
  t = c;
  t.building_min_m = 40;
  t.building_max_m = 20;
  expect_bad(t, "--building-height");
  t = c;
  t.block_m = 40;
  t.lanes = 4;
  expect_bad(t, "--block-m");
  t = c;
  t.demand_veh_per_hour = 0;
  expect_bad(t, "--demand");
  t = c;
  t.out_dir.clear();
  expect_bad(t, "--out");
}
