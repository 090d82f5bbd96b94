#pragma once
// Lidar clouds on screen. BEV PNG: top-down, one pixel per BevGrid cell, coloured by
// the label of the highest point in the cell, ego at the centre (white), +x to the
// right. I/O failures are coopsim::Error naming the path. (Clouds on disk: dataset's
// own PCD codec, coopsim/dataset/pcd_io.hpp, the one format the product writes.)
#include <array>
#include <cstdint>
#include <string>

#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/point_cloud.hpp"

namespace coopsim::raycast {

std::array<std::uint8_t, 3> label_colour(SemanticLabel label);
Image render_bev(const PointCloud& cloud, const BevGrid& grid = BevGrid{});
void save_bev_png(const std::string& path, const PointCloud& cloud,
                  const BevGrid& grid = BevGrid{});

}  // namespace coopsim::raycast
