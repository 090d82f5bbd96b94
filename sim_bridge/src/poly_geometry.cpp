// Small exact-enough polygon predicates for building outlines.
#include <algorithm>
#include <cmath>
#include <vector>

#include "coopsim/sim_bridge/poly_model.hpp"

namespace coopsim::sim_bridge {

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Proper or touching intersection of segments ab and cd.
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  auto on_segment = [](Vec2 p, Vec2 q, Vec2 r) {  // r on pq, given collinear
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  if (d1 == 0 && on_segment(c, d, a)) return true;
  if (d2 == 0 && on_segment(c, d, b)) return true;
  if (d3 == 0 && on_segment(a, b, c)) return true;
  if (d4 == 0 && on_segment(a, b, d)) return true;
  return false;
}

}  // namespace

// Edge pairs that are not neighbours, swept by x: edges sorted by their left end, and
// an edge is tested only against those whose x range overlaps its own. Real outlines
// (tens to a few thousand points) cost about n log n; a bow-tie footprint would extrude
// into a broken solid. The reader caps the points per outline (kMaxOutlinePoints), so
// even an adversarial outline whose edges all overlap in x stays bounded.
bool polygon_self_intersects(const std::vector<Vec2>& p) {
  const size_t n = p.size();
  if (n < 4) return false;
  std::vector<size_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = i;
  auto min_x = [&](size_t e) { return std::min(p[e].x, p[(e + 1) % n].x); };
  auto max_x = [&](size_t e) { return std::max(p[e].x, p[(e + 1) % n].x); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return min_x(a) < min_x(b); });
  for (size_t k = 0; k < n; ++k) {
    const size_t i = order[k];
    const double right = max_x(i);
    for (size_t m = k + 1; m < n && min_x(order[m]) <= right; ++m) {
      const size_t j = order[m];
      const size_t lo = std::min(i, j), hi = std::max(i, j);
      if (hi == lo + 1 || (lo == 0 && hi == n - 1)) continue;  // neighbours share a vertex
      if (segments_intersect(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return true;
    }
  }
  return false;
}

bool point_in_polygon(const std::vector<Vec2>& pts, Vec2 p) {
  bool inside = false;
  for (size_t i = 0, j = pts.size() - 1; i < pts.size(); j = i++) {
    const Vec2 a = pts[j], b = pts[i];
    if ((a.y <= p.y && b.y > p.y) || (b.y <= p.y && a.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

}  // namespace coopsim::sim_bridge
