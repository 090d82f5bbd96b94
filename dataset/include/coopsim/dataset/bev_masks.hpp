#pragma once
// Rasterizing ego-frame geometry into single-channel BEV masks (0 / 255) on a BevGrid,
// in the PNG orientation of bev_grid.hpp: a cell is set when its centre is inside.
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/image.hpp"

namespace coopsim::dataset {

Image empty_mask(const BevGrid& grid);
void fill_boxes(Image& mask, const BevGrid& grid, const std::vector<BevBox>& boxes);
// A filled ego-frame polygon (any shape).
void fill_ego_polygon(Image& mask, const BevGrid& grid, const std::vector<Vec2>& ego_pts);
// Number of non-zero pixels.
std::size_t count_set(const Image& mask);

}  // namespace coopsim::dataset
