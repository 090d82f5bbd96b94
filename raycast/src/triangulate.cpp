#include "coopsim/raycast/triangulate.hpp"

#include <algorithm>
#include <cmath>

namespace coopsim::raycast {
namespace {

// Twice the signed area of triangle (o, a, b): > 0 when counter-clockwise.
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool same_point(const Vec2& a, const Vec2& b) {
  return a.x == b.x && a.y == b.y;
}

// Inside or on the boundary of the counter-clockwise triangle (a, b, c).
bool in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

}  // namespace

double signed_area_m2(const std::vector<Vec2>& polygon) {
  double twice = 0.0;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    twice += a.x * b.y - b.x * a.y;
  }
  return 0.5 * twice;
}

std::vector<Vec2> clean_polygon(const std::vector<Vec2>& polygon) {
  std::vector<Vec2> out;
  out.reserve(polygon.size());
  for (const Vec2& p : polygon) {
    if (out.empty() || !same_point(out.back(), p)) out.push_back(p);
  }
  while (out.size() > 1 && same_point(out.front(), out.back())) out.pop_back();
  // Collinear vertices: the tolerance scales with the edge lengths, so it works for
  // millimetre markings and kilometre terrain alike.
  bool changed = true;
  while (changed && out.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < out.size() && out.size() >= 3; ++i) {
      const Vec2& a = out[(i + out.size() - 1) % out.size()];
      const Vec2& b = out[i];
      const Vec2& c = out[(i + 1) % out.size()];
      const double len2 = std::hypot(b.x - a.x, b.y - a.y) * std::hypot(c.x - b.x, c.y - b.y);
      if (std::abs(cross(a, b, c)) <= 1e-12 * len2 || same_point(a, c)) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  if (out.size() < 3) out.clear();
  return out;
}

std::vector<std::array<int, 3>> triangulate_polygon(const std::vector<Vec2>& polygon) {
  std::vector<std::array<int, 3>> tris;
  const int n = static_cast<int>(polygon.size());
  if (n < 3) return tris;
  tris.reserve(static_cast<std::size_t>(n - 2));
  // Work on a counter-clockwise ring of indices so that "convex" means cross > 0.
  std::vector<int> ring(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ring[static_cast<std::size_t>(i)] = i;
  if (signed_area_m2(polygon) < 0.0) std::reverse(ring.begin(), ring.end());

  std::size_t cursor = 0;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    std::size_t ear = m;  // none yet
    for (std::size_t k = 0; k < m && ear == m; ++k) {
      const std::size_t i = (cursor + k) % m;
      const Vec2& a = polygon[static_cast<std::size_t>(ring[(i + m - 1) % m])];
      const Vec2& b = polygon[static_cast<std::size_t>(ring[i])];
      const Vec2& c = polygon[static_cast<std::size_t>(ring[(i + 1) % m])];
      if (cross(a, b, c) <= 0.0) continue;  // reflex or flat: not an ear
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        if (j == i || j == (i + m - 1) % m || j == (i + 1) % m) continue;
        const Vec2& p = polygon[static_cast<std::size_t>(ring[j])];
        if (same_point(p, a) || same_point(p, b) || same_point(p, c)) continue;
        empty = !in_triangle(p, a, b, c);
      }
      if (empty) ear = i;
    }
    if (ear == m) {
      // No clean ear: the outline self-intersects. Clip the most convex corner so the
      // loop always terminates; the result covers the outline approximately.
      double best = -1e300;
      for (std::size_t i = 0; i < m; ++i) {
        const double c = cross(polygon[static_cast<std::size_t>(ring[(i + m - 1) % m])],
                               polygon[static_cast<std::size_t>(ring[i])],
                               polygon[static_cast<std::size_t>(ring[(i + 1) % m])]);
        if (c > best) best = c, ear = i;
      }
    }
    tris.push_back({ring[(ear + m - 1) % m], ring[ear], ring[(ear + 1) % m]});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(ear));
    cursor = ear == 0 ? 0 : ear - 1;
  }
  tris.push_back({ring[0], ring[1], ring[2]});
  return tris;
}

}  // namespace coopsim::raycast
