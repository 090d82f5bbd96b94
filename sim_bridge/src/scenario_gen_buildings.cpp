// Building footprints for the blocks of a netgenerate grid. Junction (i, j) of a grid
// of spacing L sits at (i L, j L); a block is the square between four junctions, less
// the carriageway (lanes x 3.2 m each side of the centre line) and a sidewalk setback.
// Each block holds 2 x 2 lots split by 4 m alleys; a lot is a rectangle, an L-shape
// (the rectangle less one corner) or empty (a yard), drawn from a seeded generator
// that is bit-for-bit portable (no std:: distributions, whose output differs across
// standard libraries).
#include <cmath>
#include <random>

#include "coopsim/sim_bridge/scenario_gen.hpp"

namespace coopsim::sim_bridge {

namespace {

constexpr double kLaneWidthM = 3.2;  // netgenerate's default.lanewidth
constexpr double kAlleyM = 4.0;

struct Rng {
  std::mt19937_64 gen;
  double uniform() { return static_cast<double>(gen() >> 11) * (1.0 / 9007199254740992.0); }
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
};

double round_dm(double v) {
  return std::round(v * 10.0) / 10.0;
}

std::vector<Vec2> rect(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Rectangle less the corner `corner` (0 = lower left, counter-clockwise), notch sized
// fx, fy of the lot: an L-shaped, non-convex outline, still counter-clockwise.
std::vector<Vec2> l_shape(double x0, double y0, double x1, double y1, int corner, double fx,
                          double fy) {
  const double nx = (x1 - x0) * fx, ny = (y1 - y0) * fy;
  switch (corner) {
    case 0:
      return {{x0 + nx, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0 + ny}, {x0 + nx, y0 + ny}};
    case 1:
      return {{x0, y0}, {x1 - nx, y0}, {x1 - nx, y0 + ny}, {x1, y0 + ny}, {x1, y1}, {x0, y1}};
    case 2:
      return {{x0, y0}, {x1, y0}, {x1, y1 - ny}, {x1 - nx, y1 - ny}, {x1 - nx, y1}, {x0, y1}};
    default:
      return {{x0, y0}, {x1, y0}, {x1, y1}, {x0 + nx, y1}, {x0 + nx, y1 - ny}, {x0, y1 - ny}};
  }
}

}  // namespace

std::vector<Building> grid_buildings(const ScenarioGenConfig& c) {
  Rng rng{std::mt19937_64(c.seed ^ 0x9e3779b97f4a7c15ULL)};
  std::vector<Building> out;
  const double inset = c.lanes * kLaneWidthM + c.setback_m;
  for (int i = 0; i + 1 < c.grid_n; ++i) {
    for (int j = 0; j + 1 < c.grid_n; ++j) {
      const double bx0 = i * c.block_m + inset, bx1 = (i + 1) * c.block_m - inset;
      const double by0 = j * c.block_m + inset, by1 = (j + 1) * c.block_m - inset;
      const double lot_w = 0.5 * (bx1 - bx0 - kAlleyM), lot_h = 0.5 * (by1 - by0 - kAlleyM);
      if (lot_w < 6.0 || lot_h < 6.0) continue;  // block too small for buildings
      for (int k = 0; k < 4; ++k) {
        const double x0 = bx0 + (k % 2) * (lot_w + kAlleyM), y0 = by0 + (k / 2) * (lot_h + kAlleyM);
        const double x1 = x0 + lot_w, y1 = y0 + lot_h;
        const double kind = rng.uniform();
        const double height = round_dm(rng.uniform(c.building_min_m, c.building_max_m));
        const double fx = rng.uniform(0.35, 0.6), fy = rng.uniform(0.35, 0.6);
        if (kind < 0.1) continue;  // a yard or car park: leaves a sight line
        Building b;
        b.id = "bldg_" + std::to_string(i) + "_" + std::to_string(j) + "_" + std::to_string(k);
        b.type = "building";
        b.height_m = height;
        // The L's notch faces the block's inside so the street front stays continuous.
        constexpr int kInnerCorner[4] = {2, 3, 1, 0};  // lot k's corner facing the block centre
        b.outline =
            kind < 0.45 ? l_shape(x0, y0, x1, y1, kInnerCorner[k], fx, fy) : rect(x0, y0, x1, y1);
        for (Vec2& p : b.outline) p = {round_dm(p.x), round_dm(p.y)};
        out.push_back(std::move(b));
      }
    }
  }
  return out;
}

}  // namespace coopsim::sim_bridge
