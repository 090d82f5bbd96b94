// Ear clipping: triangle areas sum to the polygon area for non-convex outlines; the
// static scene extrudes footprints into walls + roof.
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/raycast/lidar_scene.hpp"
#include "coopsim/raycast/triangulate.hpp"

namespace coopsim::raycast {
namespace {

bool inside_polygon(const std::vector<Vec2>& poly, Vec2 p) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    if ((poly[i].y > p.y) != (poly[j].y > p.y) &&
        p.x < (poly[j].x - poly[i].x) * (p.y - poly[i].y) / (poly[j].y - poly[i].y) + poly[i].x) {
      in = !in;
    }
  }
  return in;
}

void expect_exact_triangulation(const std::vector<Vec2>& poly, double area_m2) {
  ASSERT_NEAR(std::abs(signed_area_m2(poly)), area_m2, 1e-9);
  const auto tris = triangulate_polygon(poly);
  ASSERT_EQ(tris.size(), poly.size() - 2);
  double sum = 0.0;
  for (const auto& t : tris) {
    const Vec2 a = poly[t[0]], b = poly[t[1]], c = poly[t[2]];
    const double twice = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    ASSERT_GT(twice, 0.0) << "triangle not counter-clockwise";
    sum += 0.5 * twice;
    ASSERT_TRUE(inside_polygon(poly, {(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3}));
  }
  EXPECT_NEAR(sum, area_m2, 1e-9 * area_m2);
}

TEST(Triangulate, ConvexAndNonConvexOutlines) {
  expect_exact_triangulation({{0, 0}, {4, 0}, {4, 3}, {0, 3}}, 12.0);
  expect_exact_triangulation({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}}, 5.0);  // L
  // U shape, clockwise.
  expect_exact_triangulation({{0, 0}, {0, 3}, {1, 3}, {1, 1}, {2, 1}, {2, 3}, {3, 3}, {3, 0}}, 7.0);
  // Comb: 5 teeth of 1 x 4 on a 9 x 1 bar.
  const std::vector<Vec2> comb = {{0, 0}, {9, 0}, {9, 5}, {8, 5}, {8, 1}, {7, 1}, {7, 5},
                                  {6, 5}, {6, 1}, {5, 1}, {5, 5}, {4, 5}, {4, 1}, {3, 1},
                                  {3, 5}, {2, 5}, {2, 1}, {1, 1}, {1, 5}, {0, 5}};
  expect_exact_triangulation(comb, 9.0 + 5 * 4.0);
}

TEST(Triangulate, StarPolygon) {
  std::vector<Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 1.0 : 3.0, a = 2 * kPi * i / 10;
    star.push_back({100 + r * std::cos(a), -50 + r * std::sin(a)});
  }
  // Ten triangles (centre, v_i, v_i+1) of area 0.5 * 3 * 1 * sin(36 deg).
  expect_exact_triangulation(star, 10 * 0.5 * 3.0 * std::sin(2 * kPi / 10));
}

TEST(Triangulate, CleanRemovesClosingDuplicateAndCollinearVertices) {
  const auto c = clean_polygon({{0, 0}, {1, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}, {0, 0}});
  EXPECT_EQ(c.size(), 4u);
  EXPECT_NEAR(signed_area_m2(c), 4.0, 1e-12);
  EXPECT_TRUE(clean_polygon({{0, 0}, {1, 1}, {2, 2}}).empty());
  EXPECT_TRUE(triangulate_polygon({{0, 0}, {1, 1}}).empty());
}

TEST(StaticScene, BuildingsGetWallsAndRoofDegenerateGroundIsCounted) {
  StaticWorld w;
  w.terrain.enabled = false;
  Building l;
  l.footprint = {{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 3}, {0, 3}};
  w.buildings.push_back(l);
  w.ground.push_back({{{0, 0}, {5, 0}, {5, 5}}, 0.0, SemanticLabel::kRoad});
  w.ground.push_back({{{0, 0}, {1, 0}, {2, 0}}, 0.0, SemanticLabel::kRoad});  // zero area
  w.marking_strips.push_back({{{0, 0}, {10, 0}, {10, 10}}, 0.1, 0.0});
  const LidarScene scene(w);
  // 6 walls x 2 + roof 4 + ground 1 + markings 2 segments x 2.
  EXPECT_EQ(scene.stats().triangles, 12u + 4u + 1u + 4u);
  EXPECT_EQ(scene.stats().skipped_polygons, 1u);
}

}  // namespace
}  // namespace coopsim::raycast
