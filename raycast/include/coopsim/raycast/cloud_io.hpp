#pragma once
// Lidar clouds on disk and on screen.
//
// PCD: binary PCD v0.7 through PCL with fields x y z intensity (float32), label
// (uint8, SemanticLabel), instance (int32), ring (uint16); load_pcd() checks that every
// field is present. BEV PNG: top-down, one pixel per BevGrid cell, coloured by the
// label of the highest point in the cell, ego at the centre (white), +x to the right.
// I/O failures are coopsim::Error naming the path.
#include <array>
#include <cstdint>
#include <string>

#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/point_cloud.hpp"

namespace coopsim::raycast {

void save_pcd(const std::string& path, const PointCloud& cloud);
PointCloud load_pcd(const std::string& path);

std::array<std::uint8_t, 3> label_colour(SemanticLabel label);
Image render_bev(const PointCloud& cloud, const BevGrid& grid = BevGrid{});
void save_bev_png(const std::string& path, const PointCloud& cloud,
                  const BevGrid& grid = BevGrid{});

}  // namespace coopsim::raycast
