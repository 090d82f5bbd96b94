// Building polygons: heights from params, levels, type defaults; broken outlines
// skipped with counted warnings (tests/data/tiny.poly.xml, values hand-computed).
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/poly_model.hpp"

using namespace coopsim;
using namespace coopsim::sim_bridge;

namespace {
const std::string kData = std::string(COOPSIM_SOURCE_DIR) + "/tests/data/";
}

TEST(PolyReader, TinyPolyCountsAndHeights) {
  const PolyData d = read_polygons(kData + "tiny.poly.xml");
  ASSERT_EQ(d.buildings.size(), 4u);
  EXPECT_EQ(d.ignored_polygons, 1);
  ASSERT_EQ(d.warnings.size(), 2u);
  EXPECT_NE(d.warnings[0].find("b_line"), std::string::npos);
  EXPECT_NE(d.warnings[0].find("fewer than 3"), std::string::npos);
  EXPECT_NE(d.warnings[1].find("b_bowtie"), std::string::npos);
  EXPECT_NE(d.warnings[1].find("intersects itself"), std::string::npos);
  EXPECT_NE(d.warnings[1].find("tiny.poly.xml:23"), std::string::npos) << d.warnings[1];
  const double heights[] = {12.0, 15.0, 6.0, 9.0};
  const char* ids[] = {"b_rect", "b_l", "b_house", "b_plain"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(d.buildings[i].id, ids[i]);
    EXPECT_DOUBLE_EQ(d.buildings[i].height_m, heights[i]) << ids[i];
  }
  // Closing point dropped; outlines counter-clockwise with their true area.
  EXPECT_EQ(d.buildings[0].outline.size(), 4u);
  EXPECT_NEAR(polygon_area(d.buildings[0].outline), 100.0, 1e-9);
  EXPECT_EQ(d.buildings[1].outline.size(), 6u);
  EXPECT_NEAR(polygon_area(d.buildings[1].outline), 20.0 * 5.0 + 5.0 * 5.0, 1e-9);  // L: 125 m^2
}

TEST(PolyReader, LShapeIsNonConvexButSimple) {
  const std::vector<Vec2> l{{0, 0}, {20, 0}, {20, 5}, {5, 5}, {5, 10}, {0, 10}};
  EXPECT_FALSE(polygon_self_intersects(l));
  EXPECT_TRUE(point_in_polygon(l, {2, 8}));
  EXPECT_FALSE(point_in_polygon(l, {10, 8}));  // the notch
  EXPECT_TRUE(polygon_self_intersects({{0, 0}, {10, 10}, {10, 0}, {0, 10}}));
}

TEST(PolyReader, BadHeightAndMalformedXmlAreErrors) {
  EXPECT_THROW(parse_polygons("<additional><poly id=\"a\" type=\"building\" shape=\"0,0 1,0 1,1\">"
                              "<param key=\"height\" value=\"tall\"/></poly></additional>",
                              "x.poly.xml"),
               Error);
  try {
    parse_polygons(
        "<additional><poly id=\"a\" type=\"building\" shape=\"0,0 1,0 1,1\">"
        "<param key=\"height\" value=\"-3\"/></poly></additional>",
        "x.poly.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("height must be > 0"), std::string::npos);
  }
  try {
    parse_polygons("<additional>\n<poly id=\"a\" type=\"building\"\n</additional>", "x.poly.xml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.poly.xml:"), std::string::npos) << e.what();
  }
}

TEST(PolyReader, GeoShapesAreSkippedWithAWarning) {
  const PolyData d = parse_polygons(
      "<additional><poly id=\"g\" type=\"building\" geo=\"1\" shape=\"13.1,52.1 13.2,52.1 "
      "13.2,52.2\"/>"
      "</additional>",
      "geo.poly.xml");
  EXPECT_TRUE(d.buildings.empty());
  EXPECT_EQ(d.warnings.size(), 1u);
}

// building:levels=1e308 gave an infinite height that only the mesh builder refused,
// blaming "height_m must be > 0, got inf"; a height over 1000 m is an input error here.
TEST(PolyReader, AnImplausibleHeightIsAnErrorNamingTheParam) {
  for (const char* param : {"<param key=\"building:levels\" value=\"1e308\"/>",
                            "<param key=\"height\" value=\"5000\"/>"}) {
    try {
      parse_polygons(std::string("<additional><poly id=\"a\" type=\"building\" "
                                 "shape=\"0,0 10,0 10,10\">") +
                         param + "</poly></additional>",
                     "x.poly.xml");
      FAIL() << param;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("gives a height over 1000 m"), std::string::npos)
          << e.what();
    }
  }
}

// The x-sweep finds exactly what the all-pairs test finds (random polygons, fixed seed).
TEST(PolyReader, SweptSelfIntersectionMatchesAllPairs) {
  auto all_pairs = [](const std::vector<Vec2>& p) {
    const size_t n = p.size();
    auto cross = [](Vec2 o, Vec2 a, Vec2 b) {
      return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    };
    auto proper = [&](Vec2 a, Vec2 b, Vec2 c, Vec2 d) {  // random points: no collinear cases
      return cross(c, d, a) * cross(c, d, b) < 0 && cross(a, b, c) * cross(a, b, d) < 0;
    };
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 2; j < n; ++j)
        if (!(i == 0 && j == n - 1) && proper(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
          return true;
    return false;
  };
  std::uint64_t s = 12345;
  auto next = [&] {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) / double(1ULL << 53);
  };
  int intersecting = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<Vec2> p(4 + trial % 12);
    for (Vec2& v : p) v = {next() * 100.0, next() * 100.0};
    const bool expect = all_pairs(p);
    intersecting += expect;
    EXPECT_EQ(polygon_self_intersects(p), expect) << "trial " << trial;
  }
  EXPECT_GT(intersecting, 50);  // both outcomes were exercised
  EXPECT_LT(intersecting, 400);
}

// An outline over 20,000 points is skipped with a warning, before the superlinear test.
TEST(PolyReader, AHugeOutlineIsSkipped) {
  std::string shape;
  for (int i = 0; i < 20001; ++i) {
    const double a = 2.0 * M_PI * i / 20001.0;
    shape += std::to_string(50.0 * std::cos(a)) + "," + std::to_string(50.0 * std::sin(a)) + " ";
  }
  const PolyData d = parse_polygons(
      "<additional><poly id=\"big\" type=\"building\" shape=\"" + shape + "\"/></additional>",
      "x.poly.xml");
  EXPECT_TRUE(d.buildings.empty());
  ASSERT_EQ(d.warnings.size(), 1u);
  EXPECT_NE(d.warnings[0].find("20001 points, over the limit of 20000"), std::string::npos)
      << d.warnings[0];
}
