#include "coopsim/dataset/bev_masks.hpp"

#include "coopsim/dataset/frame_record.hpp"

namespace coopsim::dataset {

Image empty_mask(const BevGrid& grid) {
  return Image(grid.cols(), grid.rows(), 1, 0);
}

void fill_ego_polygon(Image& mask, const BevGrid& grid, const std::vector<Vec2>& ego_pts) {
  std::vector<Vec2> px;
  px.reserve(ego_pts.size());
  for (const auto& p : ego_pts) px.push_back(ego_to_png_px(grid, p.x, p.y));
  fill_polygon(mask, px, {255, 255, 255});
}

void fill_boxes(Image& mask, const BevGrid& grid, const std::vector<BevBox>& boxes) {
  for (const auto& b : boxes) fill_ego_polygon(mask, grid, bev_corners(b));
}

std::size_t count_set(const Image& mask) {
  std::size_t n = 0;
  for (const auto v : mask.data) n += v != 0;
  return n;
}

}  // namespace coopsim::dataset
