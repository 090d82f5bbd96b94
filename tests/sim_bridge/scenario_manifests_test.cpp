// Every committed scenario loads with the one manifest loader, its SUMO files exist,
// and its static world has the buildings (count and heights) its sources define.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/partners.hpp"
#include "coopsim/sim_bridge/scenario_gen.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const std::string kScenarios = std::string(COOPSIM_SOURCE_DIR) + "/scenarios/";

std::vector<double> sorted_heights(const StaticWorld& w) {
  std::vector<double> h;
  for (const auto& b : w.buildings) h.push_back(b.height_m);
  std::sort(h.begin(), h.end());
  return h;
}

bool is_convex(const std::vector<Vec2>& p) {
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec2 a = p[i], b = p[(i + 1) % p.size()], c = p[(i + 2) % p.size()];
    if ((b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x) < -1e-9) return false;
  }
  return true;
}

StaticWorld load(const std::string& name) {
  const ScenarioManifest m = load_scenario(kScenarios + name + "/scenario.yaml");
  return static_world_from_sumocfg(m.sumocfg_path);
}

}  // namespace

TEST(ScenarioManifests, EveryCommittedScenarioLoads) {
  int found = 0;
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    const fs::path manifest = entry.path() / "scenario.yaml";
    if (!fs::exists(manifest)) continue;
    ++found;
    SCOPED_TRACE(manifest.string());
    const ScenarioManifest m = load_scenario(manifest.string());
    EXPECT_EQ(m.name, entry.path().filename().string());
    EXPECT_TRUE(fs::exists(m.sumocfg_path));
    EXPECT_DOUBLE_EQ(m.step_length_s, 0.1);
    // The stress scenario (`coopsim stress`) names 64 CAVs for a few hundred steps.
    const bool stress = m.name.size() > 7 && m.name.compare(m.name.size() - 7, 7, "_stress") == 0;
    EXPECT_GE(m.duration_steps, stress ? 300 : 600);  // city_500 (the SUMO benchmark) runs 3000
    // The generated grids name their 5 CAVs; an imported city picks them by rate.
    if (stress) {
      EXPECT_EQ(m.cavs.mode, CavMode::kIds);
      EXPECT_EQ(m.cavs.ids.size(), 64u);
    } else if (m.cavs.mode == CavMode::kIds) {
      EXPECT_EQ(m.cavs.ids.size(), 5u);
    } else {
      EXPECT_EQ(m.cavs.mode, CavMode::kRate);
      EXPECT_GT(m.cavs.rate, 0.0);
    }
    EXPECT_EQ(m.lidar["preset"].as<std::string>(), "hdl64");
    EXPECT_DOUBLE_EQ(m.connectivity["range_m"].as<double>(), 70.0);
    EXPECT_EQ(m.connectivity["max_partners"].as<int>(), PartnerRule::kDefaultMaxPartners);
    EXPECT_EQ(m.split_of(0), "train");
    EXPECT_EQ(m.split_of(m.duration_steps - 1), "test");
    const StaticWorld w = static_world_from_sumocfg(m.sumocfg_path);
    EXPECT_FALSE(w.net.lanes.empty());
    EXPECT_FALSE(w.buildings.empty());
    EXPECT_TRUE(w.warnings.empty());
    EXPECT_LT(fs::file_size(w.net.path), 1024u * 1024u);  // small enough to commit
  }
  EXPECT_GE(found, 4);
}

// The soak's scenario (bench/soak.yaml) is the main job's world for an hour: the same
// net and buildings, and a CAV convoy that the real `sumo` still has on the road at the
// last step (its loop route repeats), while the background flows keep departing.
TEST(ScenarioManifests, SoakUrbanGridKeepsTheConvoyDrivingForAnHour) {
  const ScenarioManifest m = load_scenario(kScenarios + "urban_grid/soak.yaml");
  EXPECT_EQ(m.name, "urban_grid_soak");
  EXPECT_EQ(m.duration_steps, 36000);
  const StaticWorld soak = static_world_from_sumocfg(m.sumocfg_path);
  const StaticWorld main_job = load("urban_grid");
  EXPECT_EQ(soak.net.path, main_job.net.path);
  EXPECT_EQ(soak.buildings.size(), main_job.buildings.size());
  EXPECT_TRUE(soak.warnings.empty());
  test_support::TempDir t;
  const std::string trips = t / "tripinfo.xml";
  const std::string cmd = "sumo -c " + m.sumocfg_path + " --end 3600 --no-step-log --no-warnings " +
                          "--tripinfo-output " + trips + " > " + (t / "sumo.log") + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(trips);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("id=\"cav"), std::string::npos) << "a CAV finished its route";
  std::size_t arrived = 0;
  for (auto p = text.find("<tripinfo "); p != std::string::npos; p = text.find("<tripinfo ", p + 1))
    ++arrived;
  EXPECT_GT(arrived, 2000u);  // 40 flows every 60 s for the hour, plus the first fill
}

TEST(ScenarioManifests, DegradedUrbanGridCarriesTheConnectivityKnobs) {
  const ScenarioManifest m = load_scenario(kScenarios + "urban_grid/degraded.yaml");
  EXPECT_EQ(m.name, "urban_grid_degraded");
  EXPECT_TRUE(fs::exists(m.sumocfg_path));
  const YAML::Node c = m.connectivity;
  EXPECT_EQ(c["loss"]["model"].as<std::string>(), "gilbert_elliott");
  EXPECT_DOUBLE_EQ(c["loss"]["loss_bad"].as<double>(), 0.6);
  EXPECT_EQ(c["latency_steps"].as<int>(), 2);
  EXPECT_EQ(c["budget_bytes_per_step"].as<int>(), 200000);
  ASSERT_EQ(c["outages"].size(), 2u);
  EXPECT_EQ(c["outages"][0]["cav"].as<std::string>(), "cav2");
  EXPECT_EQ(c["outages"][1]["area"].size(), 4u);
  EXPECT_EQ(c["outages"][1]["end_step"].as<int>(), 450);
}

TEST(ScenarioManifests, UrbanGridBuildingsMatchTheGenerator) {
  const StaticWorld w = load("urban_grid");
  ScenarioGenConfig c;  // urban_grid/regenerate.sh uses the defaults with seed 42
  c.out_dir = "unused";
  const auto expected = grid_buildings(c);
  ASSERT_EQ(w.buildings.size(), expected.size());
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(w.buildings[i].id, expected[i].id);
    EXPECT_DOUBLE_EQ(w.buildings[i].height_m, expected[i].height_m);
    EXPECT_GE(w.buildings[i].height_m, 8.0);
    EXPECT_LE(w.buildings[i].height_m, 30.0);
  }
  EXPECT_EQ(w.net.normal_edge_count(), 80);  // 5 x 5 grid: 40 streets, both directions
}

TEST(ScenarioManifests, IntersectionBuildingsAndHeights) {
  const StaticWorld w = load("intersection");
  // 18, 24, 12, 9, 15, 10, 20, 8, 14, 4 levels x 3 m, a house (6 m); the park is ignored.
  const std::vector<double> expected{6, 8, 9, 10, 12, 12, 14, 15, 18, 20, 24};
  EXPECT_EQ(sorted_heights(w), expected);
  EXPECT_EQ(w.ignored_polygons, 1);
  EXPECT_TRUE(w.on_road({0.0, 0.0}));     // the junction
  EXPECT_FALSE(w.on_road({20.0, 20.0}));  // the NE corner building
}

TEST(ScenarioManifests, HighwayMergeBuildingsAndLanes) {
  const StaticWorld w = load("highway_merge");
  const std::vector<double> expected{8, 9, 9, 11, 25};
  EXPECT_EQ(sorted_heights(w), expected);
  for (const auto& e : w.net.edges) {
    if (e.id == "accel") {
      EXPECT_EQ(e.lanes.size(), 4u);
    } else if (e.id == "main_in") {
      EXPECT_EQ(e.lanes.size(), 3u);
    }
  }
}

TEST(ScenarioManifests, TownIsAnOsmDerivedNet) {
  const StaticWorld w = load("town");
  // Heights from town.osm's tags: height, building:levels x 3 m, or the type default.
  const std::vector<double> expected{6,  6,  6,  6,  7,  8,  9,  9,  9,  9,
                                     10, 12, 12, 14, 15, 16, 18, 18, 22, 24};
  EXPECT_EQ(sorted_heights(w), expected);
  EXPECT_EQ(w.ignored_polygons, 1);  // the park
  EXPECT_NE(w.net.location.proj_parameter.find("+proj=utm"), std::string::npos);
  EXPECT_GT(w.net.internal_lane_count(), 20);
  int multi_lane = 0, non_convex = 0;
  for (const auto& e : w.net.edges) multi_lane += e.function.empty() && e.lanes.size() >= 2;
  for (const auto& b : w.buildings) non_convex += !is_convex(b.outline);
  EXPECT_GE(multi_lane, 2);  // the lanes=4 arm and the two-lane roundabout
  EXPECT_GE(non_convex, 5);  // L, U, T outlines
}

// The lidar scene triangulates these outlines and the masks fill them even-odd: both
// need simple polygons (a folded lane would leave a hole in the road).
TEST(ScenarioManifests, RoadOutlinesAreSimplePolygons) {
  for (const char* name : {"urban_grid", "intersection", "highway_merge", "town"}) {
    const StaticWorld w = load(name);
    int bad = 0;
    for (const auto& r : w.road) {
      if (polygon_self_intersects(r.outline)) {
        ++bad;
        ADD_FAILURE() << name << ": " << (r.kind == SurfaceKind::kLane ? "lane " : "junction ")
                      << r.id;
      }
    }
    EXPECT_EQ(bad, 0) << name;
  }
}

TEST(ScenarioManifests, NonFiniteNumbersNameTheManifestAndTheKey) {
  const test_support::TempDir dir;
  const std::string sumocfg = kScenarios + "urban_grid/urban_grid.sumocfg";
  auto error_of = [&](const std::string& line) {
    const std::string path = dir / "scenario.yaml";
    std::ofstream(path) << "sumocfg: " << sumocfg << "\n" << line << "\n";
    try {
      load_scenario(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  const std::string manifest = dir / "scenario.yaml";
  EXPECT_EQ(error_of("step_length_s: .nan"),
            manifest + ": step_length_s: value '.nan' is not a finite number");
  EXPECT_EQ(error_of("cavs: {mode: rate, rate: .nan}"),
            manifest + ": cavs.rate: value '.nan' is not a finite number");
  EXPECT_EQ(error_of("step_length_s: .inf"),
            manifest + ": step_length_s: value '.inf' is not a finite number");
}

// Found by the scenario_manifest fuzzer (tests/fuzz/corpus/scenario_manifest/
// crash_split_not_a_number.yaml): yaml-cpp's conversion error escaped, naming neither
// the manifest nor the key.
TEST(ScenarioManifests, ASplitThatIsNotAStepNamesTheManifestAndTheKey) {
  const test_support::TempDir dir;
  const std::string path = dir / "scenario.yaml";
  std::ofstream(path) << "sumocfg: " << kScenarios << "urban_grid/urban_grid.sumocfg\n"
                      << "splits: {train: [0, 4x], val: [420, 510]}\n";
  try {
    load_scenario(path);
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ": splits.train: expected [begin, end] as whole numbers of steps");
  }
}

// Found by the scenario_manifest fuzzer in CI (corpus crash_sequence_key.yaml): a flow
// key that is a sequence (`{[0, 800]: x}`) threw yaml-cpp's TypedBadConversion from the
// unknown-key check.
TEST(ScenarioManifests, AKeyThatIsNotAPlainNameIsAnError) {
  const test_support::TempDir dir;
  const std::string path = dir / "scenario.yaml";
  std::ofstream(path) << "sumocfg: " << kScenarios << "urban_grid/urban_grid.sumocfg\n"
                      << "splits: {[0, 800], val: [800, 1000]}\n";
  try {
    load_scenario(path);
    FAIL() << "loaded";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": splits.<key>: a key must be a plain name");
  }
}

// Found by the scenario_manifest fuzzer (corpus crash_name_too_long.yaml): a sumocfg
// name longer than the OS allows threw std::filesystem_error from exists().
TEST(ScenarioManifests, ASumocfgNameTheOsRefusesIsNotFound) {
  const test_support::TempDir dir;
  const std::string path = dir / "scenario.yaml";
  const std::string name(300, 'x');
  std::ofstream(path) << "sumocfg: " << name << ".sumocfg\n";
  try {
    load_scenario(path);
    FAIL() << "loaded";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ": sumocfg: file not found: "), std::string::npos) << what;
  }
}
