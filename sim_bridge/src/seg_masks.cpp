// Rasterising the static world into ego-frame masks. Shapes are drawn into an image
// in PNG orientation (fill_polygon's pixel-centre rule) and flipped into grid storage,
// so a mask cell is set exactly when its centre lies inside the shape.
#include "coopsim/sim_bridge/seg_masks.hpp"

#include <algorithm>
#include <cmath>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge {

void SegConfig::validate() const {
  if (!(extent_m > 0.0 && extent_m <= 10000.0))
    throw Error("SegConfig.extent_m", "must be in (0, 10000]");
  if (size_px < 1 || size_px > 8192) throw Error("SegConfig.size_px", "must be in [1, 8192]");
  if (!(lane_width_m > 0.0 && lane_width_m <= 10.0))
    throw Error("SegConfig.lane_width_m", "must be in (0, 10]");
}

SegConfig read_seg_config(YamlReader r) {
  SegConfig c;
  r.get("extent_m", c.extent_m, 1e-3, 10000.0);
  r.get("size_px", c.size_px, 1, 8192);
  r.get("lane_width_m", c.lane_width_m, 1e-3, 10.0);
  r.get("lane_dashed", c.lane_dashed);
  r.finish();
  return c;
}

int BevMask::count() const {
  return static_cast<int>(std::count(cells.begin(), cells.end(), 1));
}

Image BevMask::to_image() const {
  const int rows = grid.rows(), cols = grid.cols();
  Image img(cols, rows, 1, 0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) img.at(c, rows - 1 - r)[0] = at(r, c) ? 255 : 0;
  }
  return img;
}

namespace {

// World point -> pixel coordinates of the PNG-oriented raster.
struct Projector {
  Pose ego;
  BevGrid grid;
  Vec2 operator()(Vec2 w) const {
    const Vec2 e = world_to_ego(ego, w.x, w.y);
    return {(e.x - grid.x_min_m) / grid.cell_m, grid.rows() - (e.y - grid.y_min_m) / grid.cell_m};
  }
  std::vector<Vec2> operator()(const std::vector<Vec2>& pts) const {
    std::vector<Vec2> out;
    out.reserve(pts.size());
    for (const Vec2& p : pts) out.push_back((*this)(p));
    return out;
  }
};

BevMask from_image(const Image& img, const BevGrid& grid) {
  BevMask m;
  m.grid = grid;
  const int rows = grid.rows(), cols = grid.cols();
  m.cells.assign(static_cast<size_t>(rows) * cols, 0);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c)
      m.cells[static_cast<size_t>(r) * cols + c] = img.at(c, rows - 1 - r)[0] ? 1 : 0;
  }
  return m;
}

constexpr std::array<std::uint8_t, 3> kOn{255, 255, 255};

}  // namespace

SegMasks render_seg_masks(const StaticWorld& world, const Pose& ego,
                          const std::vector<VehicleBox>& vehicles, const SegConfig& cfg) {
  cfg.validate();
  const BevGrid grid = BevGrid::square(cfg.extent_m, cfg.size_px);
  const Projector proj{ego, grid};
  const int n = grid.cols();
  Image road(n, n, 1, 0), lane(n, n, 1, 0), veh(n, n, 1, 0);
  // Everything whose bounding box reaches the square's circumcircle.
  const auto nearby = world.near({ego.x_m, ego.y_m}, cfg.extent_m * 0.7072 + 1.0);
  for (int i : nearby.road) fill_polygon(road, proj(world.road[i].outline), kOn);
  const double lane_px = std::max(1.0, cfg.lane_width_m / grid.cell_m);
  for (int i : nearby.markings) {
    const LaneMarking& m = world.markings[i];
    if (cfg.lane_dashed) {
      for (const auto& d : m.dashes) draw_polyline(lane, proj(d), lane_px, kOn);
    } else {
      draw_polyline(lane, proj(m.line), lane_px, kOn);
    }
  }
  for (const VehicleBox& v : vehicles) {
    const auto corners =
        box_corners({v.pose.x_m, v.pose.y_m}, v.length_m, v.width_m, v.pose.yaw_rad);
    fill_polygon(veh, proj(corners), kOn);
  }
  return {from_image(road, grid), from_image(lane, grid), from_image(veh, grid)};
}

Image render_seg_overlay(const StaticWorld& world, const Pose& ego, const SegMasks& masks) {
  const BevGrid& grid = masks.road.grid;
  const Projector proj{ego, grid};
  const int n = grid.cols();
  Image img(n, grid.rows(), 3, 0);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) img.set(x, y, {34, 52, 34});
  }
  const double half = 0.5 * std::max(grid.x_max_m - grid.x_min_m, grid.y_max_m - grid.y_min_m);
  for (int i : world.near({ego.x_m, ego.y_m}, half * 1.4143 + 1.0).buildings) {
    fill_polygon(img, proj(world.buildings[i].outline), {150, 95, 60});
  }
  auto paint = [&](const BevMask& m, std::array<std::uint8_t, 3> rgb) {
    for (int r = 0; r < grid.rows(); ++r) {
      for (int c = 0; c < grid.cols(); ++c) {
        if (m.at(r, c)) img.set(c, grid.rows() - 1 - r, rgb);
      }
    }
  };
  paint(masks.road, {110, 110, 110});
  paint(masks.lane, {250, 250, 250});
  paint(masks.vehicle, {60, 120, 255});
  fill_polygon(img, proj(box_corners({ego.x_m, ego.y_m}, 4.5, 1.8, ego.yaw_rad)), {230, 40, 40});
  return img;
}

}  // namespace coopsim::sim_bridge
