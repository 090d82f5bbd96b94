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
