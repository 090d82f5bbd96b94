// Polyline offsetting and dashing: lanes are centre lines plus a width in SUMO, the
// road surface and the painted lines are derived here once for every consumer.
#include <algorithm>
#include <cmath>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

namespace coopsim::sim_bridge {

namespace {

Vec2 left_normal(Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
  return {-dy / len, dx / len};
}

std::vector<Vec2> dedup(const std::vector<Vec2>& line) {
  std::vector<Vec2> out;
  for (const Vec2& p : line) {
    if (out.empty() || std::hypot(p.x - out.back().x, p.y - out.back().y) > 1e-6) out.push_back(p);
  }
  return out;
}

}  // namespace

std::vector<Vec2> offset_polyline(const std::vector<Vec2>& raw, double off) {
  const std::vector<Vec2> p = dedup(raw);
  if (p.size() < 2) return p;
  std::vector<Vec2> out(p.size());
  for (size_t i = 0; i < p.size(); ++i) {
    Vec2 n;
    if (i == 0) {
      n = left_normal(p[0], p[1]);
    } else if (i + 1 == p.size()) {
      n = left_normal(p[i - 1], p[i]);
    } else {
      // Mitre join: the offset point lies on both offset segments. The mitre length
      // grows as 1/cos(half turn); beyond 4x (a turn sharper than ~150 deg) it is
      // capped so a hairpin in an OSM shape does not throw a spike across the map.
      const Vec2 n1 = left_normal(p[i - 1], p[i]), n2 = left_normal(p[i], p[i + 1]);
      Vec2 m{n1.x + n2.x, n1.y + n2.y};
      const double ml = std::hypot(m.x, m.y);
      if (ml < 1e-9) {
        n = n1;
      } else {
        m = {m.x / ml, m.y / ml};
        const double scale = std::min(4.0, 1.0 / std::max(1e-9, m.x * n1.x + m.y * n1.y));
        n = {m.x * scale, m.y * scale};
      }
    }
    out[i] = {p[i].x + n.x * off, p[i].y + n.y * off};
  }
  return out;
}

std::vector<Vec2> buffer_polyline(const std::vector<Vec2>& line, double half_width_m) {
  std::vector<Vec2> left = offset_polyline(line, half_width_m);
  std::vector<Vec2> right = offset_polyline(line, -half_width_m);
  // Counter-clockwise: right side forward, left side backward.
  std::vector<Vec2> out = right;
  out.insert(out.end(), left.rbegin(), left.rend());
  return out;
}

std::vector<std::vector<Vec2>> buffer_polyline_pieces(const std::vector<Vec2>& raw, double hw) {
  const std::vector<Vec2> p = dedup(raw);
  std::vector<std::vector<Vec2>> out;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const Vec2 n = left_normal(p[i], p[i + 1]);
    const Vec2 a = p[i], b = p[i + 1];
    // Counter-clockwise rectangle: right side forward, left side back.
    out.push_back({{a.x - n.x * hw, a.y - n.y * hw},
                   {b.x - n.x * hw, b.y - n.y * hw},
                   {b.x + n.x * hw, b.y + n.y * hw},
                   {a.x + n.x * hw, a.y + n.y * hw}});
    if (i == 0) continue;
    // Bevel wedges at the joint on both sides; the inner one lies inside the overlap.
    const Vec2 m = left_normal(p[i - 1], p[i]);
    for (double side : {1.0, -1.0}) {
      std::vector<Vec2> t{a,
                          {a.x + side * m.x * hw, a.y + side * m.y * hw},
                          {a.x + side * n.x * hw, a.y + side * n.y * hw}};
      const double area = polygon_area(t);
      if (std::fabs(area) < 1e-9) continue;
      if (area < 0) std::swap(t[1], t[2]);
      out.push_back(t);
    }
  }
  return out;
}

std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& raw, double on_m,
                                             double off_m) {
  const std::vector<Vec2> p = dedup(raw);
  std::vector<std::vector<Vec2>> out;
  if (p.size() < 2) return out;
  const double period = on_m + off_m;
  double s = 0.0;  // arc length at p[i]
  std::vector<Vec2> cur;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    const Vec2 a = p[i], b = p[i + 1];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    double t = 0.0;  // distance along this segment
    while (t < len) {
      const double phase = std::fmod(s + t, period);
      const bool painting = phase < on_m;
      const double to_switch = painting ? on_m - phase : period - phase;
      const double step = std::min(to_switch, len - t);
      if (painting) {
        const Vec2 q0{a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len};
        const double t1 = t + step;
        const Vec2 q1{a.x + (b.x - a.x) * t1 / len, a.y + (b.y - a.y) * t1 / len};
        if (cur.empty()) cur.push_back(q0);
        cur.push_back(q1);
        if (step == to_switch) {
          out.push_back(cur);
          cur.clear();
        }
      }
      t += std::max(step, 1e-12);
    }
    s += len;
  }
  if (cur.size() >= 2) out.push_back(cur);
  return out;
}

}  // namespace coopsim::sim_bridge
