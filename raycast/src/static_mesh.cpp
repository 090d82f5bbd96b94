#include "static_mesh.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/raycast/triangulate.hpp"

namespace coopsim::raycast {
namespace {

struct Bounds {
  double x_min = std::numeric_limits<double>::infinity(), y_min = x_min;
  double x_max = -std::numeric_limits<double>::infinity(), y_max = x_max;
  void add(const Vec2& p) {
    x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
  }
  bool empty() const { return x_min > x_max; }
};

constexpr double kTerrainTileM = 25.0;

std::string where_of(const char* list, std::size_t i) {
  return std::string("static world: ") + list + "[" + std::to_string(i) + "]";
}

void check_finite(const std::vector<Vec2>& pts, double z, const std::string& where, Bounds& b) {
  if (!std::isfinite(z)) throw Error(where, "non-finite z");
  for (std::size_t k = 0; k < pts.size(); ++k) {
    if (!std::isfinite(pts[k].x) || !std::isfinite(pts[k].y)) {
      throw Error(where, "non-finite vertex " + std::to_string(k));
    }
    b.add(pts[k]);
  }
}

// Why a cleaned outline cannot be meshed, nullptr when it can.
const char* degenerate_reason(const std::vector<Vec2>& poly) {
  if (poly.size() < 3) return "fewer than 3 distinct non-collinear vertices";
  if (signed_area_m2(poly) == 0.0) return "zero area";
  return nullptr;
}

// Records a skipped polygon: counted, and named for the one warning line.
void skip(StaticSceneStats& stats, const char* list, std::size_t i, const std::string& id,
          const char* reason) {
  ++stats.skipped_polygons;
  stats.skipped.push_back(std::string(list) + "[" + std::to_string(i) + "]" +
                          (id.empty() ? "" : " '" + id + "'") + ": " + reason);
}

// One line per scene, not one per polygon: a city may have hundreds of empty junction
// shapes, and the lidar (and so the run) lacks every one of them.
void log_skipped(const StaticSceneStats& stats) {
  if (stats.skipped.empty()) return;
  constexpr std::size_t kShown = 5;
  std::string shown;
  for (std::size_t i = 0; i < stats.skipped.size() && i < kShown; ++i)
    shown += (i ? "; " : "") + stats.skipped[i];
  if (stats.skipped.size() > kShown) shown += "; ...";
  spdlog::warn("lidar scene: {} polygon(s) skipped, not in the lidar scene: {}",
               stats.skipped.size(), shown);
}

// Adds a flat polygon at height z; the reason when it is degenerate (skipped).
const char* add_flat_polygon(LabelledMesh& mesh, const std::vector<Vec2>& outline, double z,
                             SemanticLabel label) {
  const std::vector<Vec2> poly = clean_polygon(outline);
  if (const char* why = degenerate_reason(poly)) return why;
  const std::uint32_t base = static_cast<std::uint32_t>(mesh.xyz.size() / 3);
  for (const Vec2& p : poly) mesh.add_vertex(p.x, p.y, z);
  for (const auto& t : triangulate_polygon(poly)) {
    mesh.add_triangle(base + static_cast<std::uint32_t>(t[0]),
                      base + static_cast<std::uint32_t>(t[1]),
                      base + static_cast<std::uint32_t>(t[2]), label);
  }
  return nullptr;
}

const char* add_building(LabelledMesh& mesh, const Building& b) {
  const std::vector<Vec2> poly = clean_polygon(b.footprint);
  if (const char* why = degenerate_reason(poly)) return why;
  const double z0 = b.base_z_m, z1 = b.base_z_m + b.height_m;
  const std::uint32_t n = static_cast<std::uint32_t>(poly.size());
  const std::uint32_t base = static_cast<std::uint32_t>(mesh.xyz.size() / 3);
  for (const Vec2& p : poly) mesh.add_vertex(p.x, p.y, z0);
  for (const Vec2& p : poly) mesh.add_vertex(p.x, p.y, z1);
  for (std::uint32_t i = 0; i < n; ++i) {  // one wall quad per footprint edge
    const std::uint32_t j = (i + 1) % n;
    mesh.add_triangle(base + i, base + j, base + n + j, SemanticLabel::kBuilding);
    mesh.add_triangle(base + i, base + n + j, base + n + i, SemanticLabel::kBuilding);
  }
  for (const auto& t : triangulate_polygon(poly)) {  // roof
    mesh.add_triangle(base + n + static_cast<std::uint32_t>(t[0]),
                      base + n + static_cast<std::uint32_t>(t[1]),
                      base + n + static_cast<std::uint32_t>(t[2]), SemanticLabel::kBuilding);
  }
  return nullptr;
}

void add_strip(LabelledMesh& mesh, const MarkingStrip& s, double z) {
  const double half = 0.5 * s.width_m;
  for (std::size_t k = 0; k + 1 < s.polyline.size(); ++k) {
    const Vec2 a = s.polyline[k], b = s.polyline[k + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len == 0.0) continue;
    const double nx = -(b.y - a.y) / len * half, ny = (b.x - a.x) / len * half;
    const std::uint32_t v0 = mesh.add_vertex(a.x + nx, a.y + ny, z);
    const std::uint32_t v1 = mesh.add_vertex(a.x - nx, a.y - ny, z);
    const std::uint32_t v2 = mesh.add_vertex(b.x - nx, b.y - ny, z);
    const std::uint32_t v3 = mesh.add_vertex(b.x + nx, b.y + ny, z);
    mesh.add_triangle(v0, v1, v2, SemanticLabel::kLaneMarking);
    mesh.add_triangle(v0, v2, v3, SemanticLabel::kLaneMarking);
  }
}

}  // namespace

std::uint32_t LabelledMesh::add_vertex(double x, double y, double z) {
  xyz.push_back(static_cast<float>(x));
  xyz.push_back(static_cast<float>(y));
  xyz.push_back(static_cast<float>(z));
  return static_cast<std::uint32_t>(xyz.size() / 3 - 1);
}

void LabelledMesh::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                                SemanticLabel l) {
  index.insert(index.end(), {a, b, c});
  label.push_back(static_cast<std::uint8_t>(l));
}

StaticMeshes build_static_meshes(const StaticWorld& world) {
  StaticMeshes out;
  Bounds bounds;
  if (!std::isfinite(world.marking_lift_m) || world.marking_lift_m < 0.0) {
    throw Error("static world: marking_lift_m", "must be finite and >= 0");
  }
  for (std::size_t i = 0; i < world.ground.size(); ++i) {
    const GroundPolygon& g = world.ground[i];
    check_finite(g.outline, g.z_m, where_of("ground", i), bounds);
    if (g.label == SemanticLabel::kNone || g.label == SemanticLabel::kVehicle ||
        g.label == SemanticLabel::kBuilding) {
      throw Error(where_of("ground", i), "label must be road, lane marking or terrain");
    }
    if (const char* why = add_flat_polygon(out.ground, g.outline, g.z_m, g.label))
      skip(out.stats, "ground", i, g.id, why);
  }
  for (std::size_t i = 0; i < world.marking_polygons.size(); ++i) {
    const GroundPolygon& g = world.marking_polygons[i];
    check_finite(g.outline, g.z_m, where_of("marking_polygons", i), bounds);
    if (const char* why = add_flat_polygon(out.markings, g.outline, g.z_m + world.marking_lift_m,
                                           SemanticLabel::kLaneMarking))
      skip(out.stats, "marking_polygons", i, g.id, why);
  }
  for (std::size_t i = 0; i < world.marking_strips.size(); ++i) {
    const MarkingStrip& s = world.marking_strips[i];
    check_finite(s.polyline, s.z_m, where_of("marking_strips", i), bounds);
    if (!std::isfinite(s.width_m) || !(s.width_m > 0.0)) {
      throw Error(where_of("marking_strips", i), "width_m must be > 0");
    }
    add_strip(out.markings, s, s.z_m + world.marking_lift_m);
  }
  for (std::size_t i = 0; i < world.buildings.size(); ++i) {
    const Building& b = world.buildings[i];
    check_finite(b.footprint, b.base_z_m, where_of("buildings", i), bounds);
    if (!std::isfinite(b.height_m) || !(b.height_m > 0.0)) {
      throw Error(where_of("buildings", i),
                  "height_m must be > 0, got " + std::to_string(b.height_m));
    }
    if (const char* why = add_building(out.buildings, b))
      skip(out.stats, "buildings", i, b.id, why);
  }
  const TerrainPlane& t = world.terrain;
  if (t.enabled) {
    if (!std::isfinite(t.z_m) || !std::isfinite(t.margin_m) || !(t.margin_m > 0.0)) {
      throw Error("static world: terrain", "z_m must be finite and margin_m > 0");
    }
    if (bounds.empty()) bounds.add({0.0, 0.0});
    // Tiles rather than two giant triangles: the BVH can cull them, and float error
    // along a shared edge (where a ray may slip between two triangles) stays tiny.
    const double m = t.margin_m;
    const double x0 = bounds.x_min - m, y0 = bounds.y_min - m;
    const int nx =
        std::max(1, static_cast<int>(std::ceil((bounds.x_max + m - x0) / kTerrainTileM)));
    const int ny =
        std::max(1, static_cast<int>(std::ceil((bounds.y_max + m - y0) / kTerrainTileM)));
    const std::uint32_t base = static_cast<std::uint32_t>(out.ground.xyz.size() / 3);
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        out.ground.add_vertex(x0 + i * kTerrainTileM, y0 + j * kTerrainTileM, t.z_m);
      }
    }
    const auto v = [&](int i, int j) {
      return base + static_cast<std::uint32_t>(j * (nx + 1) + i);
    };
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        out.ground.add_triangle(v(i, j), v(i + 1, j), v(i + 1, j + 1), SemanticLabel::kTerrain);
        out.ground.add_triangle(v(i, j), v(i + 1, j + 1), v(i, j + 1), SemanticLabel::kTerrain);
      }
    }
  }
  out.stats.triangles =
      out.ground.triangles() + out.markings.triangles() + out.buildings.triangles();
  log_skipped(out.stats);
  return out;
}

}  // namespace coopsim::raycast
