// `scenario import-osm` with the real netconvert, polyconvert and randomTrips.py on
// the project's own OSM extract (scenarios/osm_town/town.osm, made by
// make_osm_extract.py): the scenario loads, its buildings carry the tagged heights,
// SUMO drives it, the committed osm_town is what the importer writes today, and bad
// input fails fast with a one-line cause.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/osm_import.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const std::string kTown = std::string(COOPSIM_SOURCE_DIR) + "/scenarios/osm_town/town.osm";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

OsmImportConfig town_into(const std::string& dir) {
  OsmImportConfig c;
  c.osm_path = kTown;
  c.out_dir = dir;
  c.name = "osm_town";  // as in scenarios/osm_town
  c.cav_rate = 0.3;
  return c;
}

// The message of the coopsim::Error `f` throws ("" and a failure if none).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no coopsim::Error thrown";
  return "";
}

}  // namespace

TEST(OsmImport, HeightTagsParseLikeOsmWrites) {
  EXPECT_DOUBLE_EQ(*parse_osm_height_m("12"), 12.0);
  EXPECT_DOUBLE_EQ(*parse_osm_height_m(" 12 m"), 12.0);
  EXPECT_DOUBLE_EQ(*parse_osm_height_m("23.5m"), 23.5);
  EXPECT_NEAR(*parse_osm_height_m("40 ft"), 12.192, 1e-9);
  EXPECT_NEAR(*parse_osm_height_m("12'6\""), 3.81, 1e-9);
  for (const char* bad : {"", "tall", "3;4", "-3", "0", "12 km", "1e3", "12,5"})
    EXPECT_FALSE(parse_osm_height_m(bad)) << bad;
  EXPECT_DOUBLE_EQ(*parse_osm_levels("2.5"), 2.5);
  for (const char* bad : {"", "3;4", "0", "-1", "two"}) EXPECT_FALSE(parse_osm_levels(bad)) << bad;
}

TEST(OsmImport, TownImportsLoadsAndDrives) {
  test_support::TempDir tmp;
  std::vector<std::string> lines;
  const OsmImportReport r =
      import_osm(town_into(tmp / "osm_town"), [&](const std::string& l) { lines.push_back(l); });
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[1].rfind("[2/5] netconvert: ", 0), 0u) << lines[1];
  ASSERT_EQ(r.stages.size(), 5u);
  EXPECT_EQ(r.stages[3].name, "randomTrips");

  for (const auto& l : lines) std::printf("[ info ] %s\n", l.c_str());
  // town.osm: 14 highway ways (a footway and a service lane: not for cars), 51 buildings.
  EXPECT_EQ(r.scan.drivable_ways, 12);
  EXPECT_EQ(r.scan.buildings, 51);
  EXPECT_EQ(r.buildings, 51);
  EXPECT_EQ(r.heights_from_tag + r.heights_from_levels + r.heights_default, 51);
  EXPECT_TRUE(r.ignored_height_tags.empty());
  for (const char* log : {"netconvert", "polyconvert", "randomTrips.fill", "randomTrips.traffic"})
    EXPECT_TRUE(fs::exists(tmp / ("osm_town/" + std::string(log) + ".log"))) << log;
  EXPECT_FALSE(fs::exists(tmp / "osm_town/osm_town.traffic.rou.xml")) << "--validate by-product";

  const ScenarioManifest m = load_scenario(r.manifest_path);
  EXPECT_EQ(m.name, "osm_town");
  EXPECT_EQ(m.duration_steps, 600);
  EXPECT_EQ(m.cavs.mode, CavMode::kRate);
  EXPECT_DOUBLE_EQ(m.cavs.rate, 0.3);
  EXPECT_EQ(m.cavs.seed, 42u);
  EXPECT_EQ(m.lidar["preset"].as<std::string>(), "hdl64");
  EXPECT_EQ(m.split_of(599), "test");

  const StaticWorld w = static_world_from_sumocfg(m.sumocfg_path);
  EXPECT_TRUE(w.warnings.empty());
  EXPECT_EQ(w.net.normal_edge_count(), r.edges);
  EXPECT_GE(r.edges, 40);  // 17 streets, both ways, split at crossings
  EXPECT_GT(r.lanes, r.edges) << "the 4-lane primary arm";
  EXPECT_EQ(r.traffic_lights, 2);  // the two highway=traffic_signals crossings
  EXPECT_NE(w.net.location.proj_parameter.find("+proj=utm"), std::string::npos);
  EXPECT_EQ(w.ignored_polygons, 1);  // the park
  std::map<std::string, double> height;
  for (const auto& b : w.buildings) height[b.id] = b.height_m;
  ASSERT_EQ(height.size(), 51u);
  EXPECT_DOUBLE_EQ(height["5001"], 12.0);  // height="12 m"
  EXPECT_DOUBLE_EQ(height["5002"], 15.0);  // building:levels=5 x 3 m
  EXPECT_DOUBLE_EQ(height["5003"], 23.5);  // height="23.5"
  EXPECT_DOUBLE_EQ(height["5004"], 9.0);   // no tag: the reader's default
  EXPECT_DOUBLE_EQ(height["5005"], 31.0);  // height wins over building:levels=8
  EXPECT_DOUBLE_EQ(height["5006"], 6.0);   // house, 2 levels
  for (const auto& b : w.buildings)
    for (const Vec2& p : b.outline) EXPECT_FALSE(w.on_road(p)) << b.id;
  // The lidar scene triangulates road outlines and the masks fill them even-odd.
  for (const auto& road : w.road) EXPECT_FALSE(polygon_self_intersects(road.outline)) << road.id;

  // SUMO drives it: a few hundred steps with traffic from the start and CAVs drawn.
  SimBridge bridge(m, SimBridgeOptions{});
  size_t at_step_50 = 0;
  for (int step = 0; step < 300 && !bridge.ended(); ++step) {
    const WorldState& ws = bridge.step();
    if (step == 50) at_step_50 = ws.vehicles.size();
  }
  const BridgeStats s = bridge.stats();
  bridge.close();
  EXPECT_GE(at_step_50, 10u) << "the pre-fill";
  EXPECT_GE(s.vehicles_seen, 20);
  EXPECT_GE(s.cavs, 3) << "30 % of the vehicles";
  EXPECT_LE(s.cavs, s.vehicles_seen / 2);
}

// The committed scenarios/osm_town is the importer's output for town.osm as it is
// today (regenerate.sh): any change to the tools' options or our writers shows here.
TEST(OsmImport, CommittedOsmTownIsCurrent) {
  test_support::TempDir tmp;
  import_osm(town_into(tmp / "osm_town"));
  const fs::path committed = fs::path(COOPSIM_SOURCE_DIR) / "scenarios/osm_town";
  int files = 0;
  for (const auto& e : fs::directory_iterator(tmp / "osm_town")) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".log") continue;
    ++files;
    ASSERT_TRUE(fs::exists(committed / name)) << name;
    EXPECT_EQ(slurp(e.path()), slurp(committed / name))
        << name << " differs: run scenarios/osm_town/regenerate.sh";
    EXPECT_EQ(slurp(e.path()).find("generated on"), std::string::npos) << name;
  }
  // manifest, sumocfg, net, poly, vtypes, fill + traffic trips
  EXPECT_EQ(files, 7);
}

TEST(OsmImport, BadInputFailsFastWithOneLine) {
  test_support::TempDir tmp;
  auto import_of = [&](const std::string& osm) {
    OsmImportConfig c;
    c.osm_path = osm;
    c.out_dir = tmp / "out";
    const auto t0 = std::chrono::steady_clock::now();
    const std::string msg = error_of([&] { import_osm(c); });
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1.0);
    EXPECT_FALSE(fs::exists(c.out_dir)) << "no output before the input is checked";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    return msg;
  };
  std::string msg = import_of(tmp / "missing.osm");
  EXPECT_NE(msg.find("missing.osm: OSM file not found"), std::string::npos) << msg;

  write(tmp / "town.osm.pbf", std::string("\x00\x00\x00\x0dOSMHeader", 14));
  msg = import_of(tmp / "town.osm.pbf");
  EXPECT_NE(msg.find("not OSM XML"), std::string::npos) << msg;

  write(tmp / "net.osm", "<?xml version='1.0'?>\n<net version='1.9'/>\n");
  msg = import_of(tmp / "net.osm");
  EXPECT_NE(msg.find("not OSM XML (root element <net>, expected <osm>)"), std::string::npos) << msg;

  write(tmp / "broken.osm", "<osm version='0.6'>\n  <node id='1' lat='50' lon='7'>\n</osm>\n");
  msg = import_of(tmp / "broken.osm");
  EXPECT_NE(msg.find("not OSM XML"), std::string::npos) << msg;

  // Footways and buildings only: nothing a car can drive on.
  write(tmp / "paths.osm",
        "<osm version='0.6'>\n"
        "  <node id='1' lat='50.0' lon='7.0'/><node id='2' lat='50.001' lon='7.0'/>\n"
        "  <node id='3' lat='50.001' lon='7.001'/>\n"
        "  <way id='10'><nd ref='1'/><nd ref='2'/><tag k='highway' v='footway'/></way>\n"
        "  <way id='11'><nd ref='1'/><nd ref='2'/><nd ref='3'/><nd ref='1'/>"
        "<tag k='building' v='yes'/></way>\n"
        "</osm>\n");
  msg = import_of(tmp / "paths.osm");
  EXPECT_NE(msg.find("paths.osm: no drivable roads"), std::string::npos) << msg;
}

TEST(OsmImport, BadOptionsNameTheOption) {
  auto expect_bad = [](OsmImportConfig c, const std::string& opt) {
    const std::string msg = error_of([&] { c.validate(); });
    EXPECT_NE(msg.find(opt), std::string::npos) << msg;
  };
  OsmImportConfig c;
  c.osm_path = "x.osm";
  c.out_dir = "x";
  EXPECT_NO_THROW(c.validate());
  OsmImportConfig t = c;
  t.cav_rate = 1.5;
  expect_bad(t, "--cav-rate");
  t = c;
  t.cav_rate = 0.0;
  expect_bad(t, "--cav-rate");
  t = c;
  t.demand_veh_per_hour = 10;
  expect_bad(t, "--demand");
  t = c;
  t.duration_steps = 5;
  expect_bad(t, "--duration-steps");
  t = c;
  t.out_dir.clear();
  expect_bad(t, "--out");
}

// A tool that fails is named with its exit status, its log and the log's tail: here
// netconvert on a broken type map (a SUMO_HOME that is not SUMO's).
TEST(OsmImport, FailingToolIsNamedWithStatusAndLogTail) {
  test_support::TempDir tmp;
  const fs::path home = tmp.path() / "sumo_home";
  fs::create_directories(home / "tools");
  fs::create_directories(home / "data" / "typemap");
  write(home / "tools" / "randomTrips.py", "raise SystemExit(3)\n");
  for (const char* f : {"osmNetconvert.typ.xml", "osmPolyconvert.typ.xml"})
    write(home / "data" / "typemap" / f, "this is not a type map\n");
  OsmImportConfig c = town_into(tmp / "out");
  c.sumo_home = home.string();
  const std::string msg = error_of([&] { import_osm(c); });
  EXPECT_NE(msg.find("scenario import-osm: netconvert (log " + (tmp / "out/netconvert.log")),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("failed (exit status 1)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid document structure"), std::string::npos) << msg;  // the log
}
