// Road surface, markings and the spatial index on the hand-made tiny net, where every
// boundary is known: road y in [-6.4, 3.2] for x in [0, 100], J1's box to x = 104.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <set>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/test_support/temp_dir.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {

const std::string kData = std::string(COOPSIM_SOURCE_DIR) + "/tests/data/";

StaticWorld tiny() {
  return load_static_world(kData + "tiny.net.xml", {kData + "tiny.poly.xml"});
}

}  // namespace

TEST(StaticWorldSurface, PointInRoadAtKnownCoordinates) {
  const StaticWorld w = tiny();
  // 4 drivable lanes (incl. the internal one) + J1; J0 has a 2-point shape. The
  // internal U-turn (radius ~1.6 m = half its width) would fold: it comes in pieces.
  std::set<std::string> ids;
  int uturn_pieces = 0;
  for (const auto& r : w.road) {
    ids.insert(r.id);
    uturn_pieces += r.id == ":J1_0_0";
    EXPECT_FALSE(polygon_self_intersects(r.outline)) << r.id;
  }
  EXPECT_EQ(ids, (std::set<std::string>{"E0_0", "E0_1", "-E0_0", ":J1_0_0", "J1"}));
  EXPECT_GT(uturn_pieces, 1);
  EXPECT_EQ(w.road.size(), 4u + uturn_pieces);
  EXPECT_TRUE(w.on_road({101.0, 0.0}));  // inside the U-turn's fold
  EXPECT_TRUE(w.on_road({50, -4.8}));
  EXPECT_TRUE(w.on_road({50, -6.3}));
  EXPECT_FALSE(w.on_road({50, -6.5}));
  EXPECT_TRUE(w.on_road({50, 3.1}));
  EXPECT_FALSE(w.on_road({50, 3.3}));
  EXPECT_TRUE(w.on_road({103.5, -5.0}));  // junction box
  EXPECT_FALSE(w.on_road({104.5, 0.0}));
  EXPECT_FALSE(w.on_road({-0.5, 0.0}));
  EXPECT_FALSE(w.on_road({50, 20.0}));  // pedestrian path is not drivable
  EXPECT_FALSE(w.on_road({20, 12.0}));  // inside building b_rect
}

TEST(StaticWorldSurface, LaneOutlineIsTheBufferedCentreLine) {
  const std::vector<Vec2> poly = buffer_polyline({{0, 0}, {10, 0}, {10, 10}}, 1.0);
  // Right-angle turn: area = (10 + 1) * 2 + (10 - 1) * 2 = 40 m^2 with a mitred corner.
  EXPECT_NEAR(polygon_area(poly), 40.0, 1e-9);
  const auto off = offset_polyline({{0, 0}, {10, 0}}, 2.0);
  EXPECT_DOUBLE_EQ(off[0].y, 2.0);  // positive = left of travel
}

TEST(StaticWorldSurface, MarkingsOfTheTinyNet) {
  const StaticWorld w = tiny();
  // E0: kerb, dashed boundary, left line; -E0: kerb, left line; P: pedestrian only.
  ASSERT_EQ(w.markings.size(), 5u);
  int dashed = 0, solid = 0;
  for (const auto& m : w.markings) {
    if (m.dashed) {
      ++dashed;
      EXPECT_EQ(m.edge_id, "E0");
      EXPECT_EQ(m.kind, MarkingKind::kLaneBoundary);
      EXPECT_NEAR(m.line[0].y, -3.2, 1e-9);
      // 3 m paint / 6 m gap over 100 m: dashes start at 0, 9, ..., 99 -> 12 pieces.
      ASSERT_EQ(m.dashes.size(), 12u);
      EXPECT_NEAR(m.dashes[1][0].x, 9.0, 1e-9);
      EXPECT_NEAR(m.dashes[1].back().x, 12.0, 1e-9);
      EXPECT_NEAR(m.dashes.back().back().x, 100.0, 1e-9);
    } else {
      ++solid;
      const double y = m.line[0].y;
      const bool known =
          std::fabs(y + 6.4) < 1e-9 || std::fabs(y) < 1e-9 || std::fabs(y - 3.2) < 1e-9;
      EXPECT_TRUE(known) << "solid line at y = " << y;
      EXPECT_EQ(m.dashes.size(), 1u);
    }
  }
  EXPECT_EQ(dashed, 1);
  EXPECT_EQ(solid, 4);
  const auto polys = w.marking_polygons({0});
  ASSERT_EQ(polys.size(), 1u);
  EXPECT_NEAR(std::fabs(polygon_area(polys[0])), 100.0 * 0.15, 1e-6);
}

TEST(StaticWorldSurface, SpatialIndexFindsWhatIsNear) {
  const StaticWorld w = tiny();
  // Around b_house (70..80, -20..-12): within 2 m only that building.
  auto n = w.near({75, -16}, 2.0);
  ASSERT_EQ(n.buildings.size(), 1u);
  EXPECT_EQ(w.buildings[n.buildings[0]].id, "b_house");
  EXPECT_TRUE(n.road.empty());
  // Within 80 m of the road centre: all four buildings, all surfaces and markings.
  n = w.near({50, 0}, 80.0);
  EXPECT_EQ(n.buildings.size(), 4u);
  EXPECT_EQ(n.road.size(), w.road.size());
  EXPECT_EQ(n.markings.size(), 5u);
  // Far away: nothing.
  n = w.near({1000, 1000}, 80.0);
  EXPECT_TRUE(n.road.empty() && n.markings.empty() && n.buildings.empty());
}

TEST(StaticWorldSurface, SpatialIndexMatchesBruteForce) {
  SpatialIndex idx(7.0);
  std::vector<Bbox> boxes;
  for (int i = 0; i < 200; ++i) {
    const double x = std::fmod(i * 37.3, 300.0) - 150.0, y = std::fmod(i * 91.7, 300.0) - 150.0;
    boxes.push_back({x, y, x + (i % 5) * 3.0, y + (i % 3) * 4.0});
    idx.insert(i, boxes.back());
  }
  for (const Vec2 c : {Vec2{0, 0}, Vec2{-120, 40}, Vec2{77, -3}}) {
    std::vector<int> brute;
    for (int i = 0; i < 200; ++i) {
      if (boxes[i].distance_to(c) <= 35.0) brute.push_back(i);
    }
    EXPECT_EQ(idx.query(c, 35.0), brute);
  }
}

TEST(StaticWorldSurface, FromSumocfgResolvesRelativePaths) {
  const StaticWorld w = static_world_from_sumocfg(kData + "tiny.sumocfg");
  EXPECT_EQ(w.net.lanes.size(), 5u);
  EXPECT_EQ(w.buildings.size(), 4u);
  EXPECT_EQ(w.ignored_polygons, 1);
  EXPECT_EQ(w.warnings.size(), 2u);
}

TEST(StaticWorldSurface, SumocfgWithoutNetIsAnError) {
  EXPECT_THROW(static_world_from_sumocfg(kData + "tiny.poly.xml"), Error);
}

TEST(StaticWorldSurface, SpatialIndexCopesWithAbsurdShapes) {
  SpatialIndex idx(20.0);
  for (int i = 0; i < 50; ++i) idx.insert(i, {i * 30.0, 0.0, i * 30.0 + 5.0, 5.0});
  idx.insert(99, {-5e5, -1.0, 5e5, 1.0});  // a 1000 km lane: side list, not 50k cells
  const auto near_far_end = idx.query({4.9e5, 0.0}, 10.0);
  ASSERT_EQ(near_far_end.size(), 1u);
  EXPECT_EQ(near_far_end[0], 99);
  EXPECT_EQ(idx.query({62.0, 2.0}, 1.0), (std::vector<int>{2, 99}));
  EXPECT_THROW(idx.insert(100, {0.0, 0.0, 1e9, 1.0}), Error);
  EXPECT_THROW(idx.query({0.0, 0.0}, -1.0), Error);
}

TEST(StaticWorldSurface, BadConfigIsAnError) {
  StaticWorldConfig c;
  c.dash_on_m = 0.0;  // would never advance along a dashed line
  EXPECT_THROW(load_static_world(kData + "tiny.net.xml", {}, c), Error);
  c = {};
  c.index_cell_m = 0.0;
  EXPECT_THROW(load_static_world(kData + "tiny.net.xml", {}, c), Error);
}

TEST(StaticWorldSurface, SumocfgWithMissingAdditionalFileNamesIt) {
  const std::string cfg = std::string(COOPSIM_BINARY_DIR) + "/missing_add.sumocfg";
  std::ofstream(cfg)
      << "<configuration><input><net-file value=\"" << kData
      << "tiny.net.xml\"/><additional-files value=\"nope.poly.xml\"/></input></configuration>";
  try {
    static_world_from_sumocfg(cfg);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.poly.xml"), std::string::npos) << e.what();
  }
}

TEST(StaticWorldSurface, TightTurnsBecomeSimplePieces) {
  // A 1 m hook with a 1.6 m half width: the mitred outline folds on the inside.
  const std::vector<Vec2> hook{{0, 0}, {1, 0}, {1, 1}};
  EXPECT_TRUE(polygon_self_intersects(buffer_polyline(hook, 1.6)));
  const auto pieces = buffer_polyline_pieces(hook, 1.6);
  ASSERT_EQ(pieces.size(), 4u);  // two rectangles + a bevel wedge on each side
  auto covered = [&](Vec2 p) {
    for (const auto& q : pieces) {
      EXPECT_FALSE(polygon_self_intersects(q));
      EXPECT_GT(polygon_area(q), 0.0);  // counter-clockwise
      if (point_in_polygon(q, p)) return true;
    }
    return false;
  };
  for (const Vec2 p :
       {Vec2{0.5, 0.5}, Vec2{0.9, 0.1}, Vec2{0.2, -1.5}, Vec2{2.5, 0.5}, Vec2{1.5, 0.9}}) {
    EXPECT_TRUE(covered(p)) << p.x << "," << p.y;
  }
  for (const Vec2 p : {Vec2{3.0, 0.5}, Vec2{0.5, -1.7}, Vec2{-1.7, 0.5}, Vec2{1.0, 1.7}}) {
    EXPECT_FALSE(covered(p)) << p.x << "," << p.y;
  }
}

TEST(StaticWorldSurface, SkippedBuildingsAreCountedAndLoggedOnce) {
  // Before: run, gen-data and lidar dropped these without a word (only `coopsim world
  // render` printed the reader's warnings).
  const test_support::TempDir dir;
  std::ofstream(dir / "bad.poly.xml")
      << "<additional>\n"
      << "<poly id=\"bow_a\" type=\"building\" shape=\"0,20 10,30 10,20 0,30\"/>\n"
      << "<poly id=\"two_pts\" type=\"building\" shape=\"40,20 50,20\"/>\n"
      << "<poly id=\"ok\" type=\"building\" shape=\"60,20 70,20 70,30 60,30\"/>\n";
  for (int i = 0; i < 5; ++i)
    std::ofstream(dir / "bad.poly.xml", std::ios::app)
        << "<poly id=\"bow_" << i << "\" type=\"building\" shape=\"" << 80 + 20 * i << ",20 "
        << 90 + 20 * i << ",30 " << 90 + 20 * i << ",20 " << 80 + 20 * i << ",30\"/>\n";
  std::ofstream(dir / "bad.poly.xml", std::ios::app) << "</additional>\n";

  std::ostringstream log;
  const auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "test", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));
  const StaticWorld w = load_static_world(kData + "tiny.net.xml", {dir / "bad.poly.xml"});
  spdlog::set_default_logger(previous);

  EXPECT_EQ(w.buildings.size(), 1u);
  EXPECT_EQ(w.skipped_buildings, (std::vector<std::string>{"bow_a", "two_pts", "bow_0", "bow_1",
                                                           "bow_2", "bow_3", "bow_4"}));
  const std::string text = log.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_NE(text.find("[warning] static world: 7 building polygon(s) skipped"), std::string::npos)
      << text;
  EXPECT_NE(text.find(": bow_a, two_pts, bow_0, bow_1, bow_2, ...\n"), std::string::npos) << text;
}
