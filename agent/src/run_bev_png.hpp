#pragma once
// A BEV picture of one CAV at one step, in bev_grid.hpp's PNG orientation (ego looks
// right): predicted segmentation as background tint (road grey, lane white, vehicle
// blue), the ego's points (light grey), partners' points (orange), ground-truth boxes
// (green outlines) and predicted boxes (red outlines).
#include <string>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/point_cloud.hpp"
#include "coopsim/server/ap_accumulator.hpp"

namespace coopsim::agent {

struct BevPicture {
  BevGrid grid;                          // picture area, one pixel per cell
  BevGrid seg_grid;                      // grid of seg_labels
  std::vector<std::uint8_t> seg_labels;  // core_model SegClass per cell
  const PointCloud* ego_cloud = nullptr;
  std::vector<PointCloud> partner_clouds;  // already in the ego frame
  std::vector<server::GtBox> gt;
  std::vector<BevBox> predicted;
};

void write_bev_png(const std::string& path, const BevPicture& pic);

}  // namespace coopsim::agent
