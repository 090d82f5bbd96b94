#include <limits>
#include <vector>

#include "coopsim/raycast/cloud_io.hpp"

namespace coopsim::raycast {

std::array<std::uint8_t, 3> label_colour(SemanticLabel label) {
  switch (label) {
    case SemanticLabel::kRoad:
      return {90, 90, 90};
    case SemanticLabel::kLaneMarking:
      return {255, 220, 0};
    case SemanticLabel::kTerrain:
      return {60, 140, 60};
    case SemanticLabel::kBuilding:
      return {170, 90, 60};
    case SemanticLabel::kVehicle:
      return {30, 140, 255};
    case SemanticLabel::kNone:
      break;
  }
  return {255, 0, 255};
}

Image render_bev(const PointCloud& cloud, const BevGrid& grid) {
  const int rows = grid.rows(), cols = grid.cols();
  Image img(cols, rows, 3, 0);
  // The top-most point of a cell decides its colour, as seen from above.
  std::vector<float> top(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols),
                         -std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    int row = 0, col = 0;
    if (!grid.cell_of(cloud.x[i], cloud.y[i], row, col)) continue;
    float& z = top[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) +
                   static_cast<std::size_t>(col)];
    if (cloud.z[i] <= z) continue;
    z = cloud.z[i];
    img.set(col, rows - 1 - row, label_colour(static_cast<SemanticLabel>(cloud.label[i])));
  }
  int row = 0, col = 0;
  if (grid.cell_of(0.0, 0.0, row, col)) {
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if (img.inside(col + dc, rows - 1 - row + dr))
          img.set(col + dc, rows - 1 - row + dr, {255, 255, 255});
      }
    }
  }
  return img;
}

void save_bev_png(const std::string& path, const PointCloud& cloud, const BevGrid& grid) {
  write_png(path, render_bev(cloud, grid));
}

}  // namespace coopsim::raycast
