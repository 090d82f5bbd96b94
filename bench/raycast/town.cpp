#include "town.hpp"

#include <cmath>

namespace coopsim::raycast::bench {
namespace {

// Small deterministic generator (the benchmark must build the same town every run).
struct Lcg {
  std::uint64_t s;
  double uniform() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

double pitch_m(const TownSpec& t) {
  return t.block_m + t.street_m;
}

// A superellipse-ish outline with radial notches: non-convex, `n` vertices.
std::vector<Vec2> footprint(Vec2 c, double half_m, int n, Lcg& rng) {
  std::vector<Vec2> pts;
  const double notches = 4.0 + std::floor(rng.uniform() * 4.0);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    const double ca = std::cos(a), sa = std::sin(a);
    const double p = 4.0;  // squareness
    const double r =
        half_m / std::pow(std::pow(std::abs(ca), p) + std::pow(std::abs(sa), p), 1.0 / p);
    const double wobble = 1.0 - 0.18 * (0.5 + 0.5 * std::cos(notches * a));
    pts.push_back({c.x + r * wobble * ca, c.y + r * wobble * sa});
  }
  return pts;
}

}  // namespace

StaticWorld make_town(const TownSpec& t) {
  StaticWorld w;
  Lcg rng{t.seed};
  const double pitch = pitch_m(t), extent = t.blocks * pitch + t.street_m;
  // Streets: one road rectangle per street line, markings dashed along the centre.
  for (int k = 0; k <= t.blocks; ++k) {
    const double c = k * pitch + 0.5 * t.street_m;
    const double lo = c - 0.5 * t.street_m, hi = c + 0.5 * t.street_m;
    w.ground.push_back({{{lo, 0}, {hi, 0}, {hi, extent}, {lo, extent}}, 0.0, SemanticLabel::kRoad});
    w.ground.push_back({{{0, lo}, {extent, lo}, {extent, hi}, {0, hi}}, 0.0, SemanticLabel::kRoad});
    for (double s = 0.0; s + 3.0 < extent; s += 9.0) {
      w.marking_strips.push_back({{{c, s}, {c, s + 3.0}}, 0.15, 0.0});
      w.marking_strips.push_back({{{s, c}, {s + 3.0, c}}, 0.15, 0.0});
    }
  }
  // Blocks: sidewalk/grass patch plus buildings.
  const double cell = t.block_m / t.buildings_per_side;
  for (int bx = 0; bx < t.blocks; ++bx) {
    for (int by = 0; by < t.blocks; ++by) {
      const double x0 = t.street_m + bx * pitch, y0 = t.street_m + by * pitch;
      w.ground.push_back(
          {{{x0, y0}, {x0 + t.block_m, y0}, {x0 + t.block_m, y0 + t.block_m}, {x0, y0 + t.block_m}},
           0.0,
           SemanticLabel::kTerrain});
      for (int i = 0; i < t.buildings_per_side; ++i) {
        for (int j = 0; j < t.buildings_per_side; ++j) {
          Building b;
          const Vec2 c{x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell};
          b.footprint = footprint(c, 0.42 * cell, t.footprint_vertices, rng);
          b.height_m = 8.0 + 32.0 * rng.uniform();
          w.buildings.push_back(std::move(b));
        }
      }
    }
  }
  w.terrain.margin_m = 150.0;
  return w;
}

std::vector<VehicleInstance> town_vehicles(const TownSpec& t, int count, double phase_m) {
  std::vector<VehicleInstance> out;
  Lcg rng{t.seed * 7919 + 13};
  const double pitch = pitch_m(t), extent = t.blocks * pitch + t.street_m;
  for (int i = 0; i < count; ++i) {
    const int street = static_cast<int>(rng.uniform() * (t.blocks + 1));
    const bool along_y = rng.uniform() < 0.5;
    const double lane = rng.uniform() < 0.5 ? -1.0 : 1.0;  // right-hand traffic
    const double s = std::fmod(rng.uniform() * extent + lane * phase_m + 10 * extent, extent);
    const double c = street * pitch + 0.5 * t.street_m + lane * 0.25 * t.street_m;
    VehicleInstance v;
    v.instance_id = i;
    v.box.length_m = 4.0 + rng.uniform();
    v.box.width_m = 1.8 + 0.2 * rng.uniform();
    v.box.height_m = 1.4 + 0.4 * rng.uniform();
    v.box.pose.x_m = along_y ? c : s;
    v.box.pose.y_m = along_y ? s : c;
    v.box.pose.yaw_rad = along_y ? (lane > 0 ? kPi / 2 : -kPi / 2) : (lane > 0 ? 0.0 : kPi);
    out.push_back(v);
  }
  return out;
}

}  // namespace coopsim::raycast::bench
