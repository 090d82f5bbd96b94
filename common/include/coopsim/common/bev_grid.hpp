#pragma once
// The one bird's-eye-view raster convention of coopsim, shared by the BEV input of
// the model, the segmentation masks, the reconstruction targets and every BEV PNG.
//
//   frame:   the ego/sensor frame (x forward, y left), metres.
//   cell:    col = floor((x - x_min_m) / cell_m), row = floor((y - y_min_m) / cell_m).
//   storage: row-major [row][col], i.e. a tensor [C, H = rows (y), W = cols (x)], which
//            is also torch's affine_grid convention (grid x -> W, grid y -> H).
//   PNG:     image row = rows - 1 - row, so +x points right and +y points up
//            (the ego looks to the right of the picture).
#include <cmath>

#include "coopsim/common/geometry.hpp"

namespace coopsim {

struct BevGrid {
  double x_min_m = -51.2, x_max_m = 51.2;
  double y_min_m = -51.2, y_max_m = 51.2;
  double cell_m = 0.4;

  int cols() const { return static_cast<int>(std::lround((x_max_m - x_min_m) / cell_m)); }
  int rows() const { return static_cast<int>(std::lround((y_max_m - y_min_m) / cell_m)); }

  // Cell of a point; false when outside the grid.
  bool cell_of(double x_m, double y_m, int& row, int& col) const {
    if (x_m < x_min_m || x_m >= x_max_m || y_m < y_min_m || y_m >= y_max_m) return false;
    col = static_cast<int>((x_m - x_min_m) / cell_m);
    row = static_cast<int>((y_m - y_min_m) / cell_m);
    return col >= 0 && col < cols() && row >= 0 && row < rows();
  }
  Vec2 cell_centre(int row, int col) const {
    return {x_min_m + (col + 0.5) * cell_m, y_min_m + (row + 0.5) * cell_m};
  }
  // A square grid of `size_px` cells over `extent_m` metres centred on the ego.
  static BevGrid square(double extent_m, int size_px) {
    BevGrid g;
    g.x_min_m = g.y_min_m = -0.5 * extent_m;
    g.x_max_m = g.y_max_m = 0.5 * extent_m;
    g.cell_m = extent_m / size_px;
    return g;
  }
};

// World point -> ego frame of `ego` (2D, yaw only).
inline Vec2 world_to_ego(const Pose& ego, double x_m, double y_m) {
  const double dx = x_m - ego.x_m, dy = y_m - ego.y_m;
  const double c = std::cos(ego.yaw_rad), s = std::sin(ego.yaw_rad);
  return {c * dx + s * dy, -s * dx + c * dy};
}

inline Vec2 ego_to_world(const Pose& ego, double x_m, double y_m) {
  const double c = std::cos(ego.yaw_rad), s = std::sin(ego.yaw_rad);
  return {ego.x_m + c * x_m - s * y_m, ego.y_m + s * x_m + c * y_m};
}

}  // namespace coopsim
