#pragma once
// A BEV picture of one CAV at one step, in bev_grid.hpp's PNG orientation (ego looks
// right), with a legend strip below the BEV area:
//   - the predicted segmentation as a faint underlay (road dark grey, lane grey,
//     vehicle dark blue): it explains where the boxes sit without hiding the points;
//   - the ego's points (near white) and each partner's points in the ego frame in a
//     colour of its own (bev_partner_colour(i), i = order of `partners`), so a reader
//     sees which partner filled which gap;
//   - ground-truth boxes (green, dark green when no lidar saw them) and predicted
//     boxes (red).
// Only the partners whose messages the agent used belong in `partners`: with none,
// the picture has no partner-coloured pixel at all (the legend lists only those used).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/point_cloud.hpp"
#include "coopsim/server/ap_accumulator.hpp"

namespace coopsim::jobs {

struct BevPartnerCloud {
  std::string sender;
  PointCloud cloud;  // already in the ego's sensor frame
};

struct BevPicture {
  BevGrid grid;                          // picture area, one pixel per cell
  BevGrid seg_grid;                      // grid of seg_labels
  std::vector<std::uint8_t> seg_labels;  // 0 none, 1 vehicle, 2 road, 3 lane per cell
  std::string ego_id;
  const PointCloud* ego_cloud = nullptr;
  std::vector<BevPartnerCloud> partners;
  std::vector<server::GtBox> gt;
  std::vector<BevBox> predicted;
};

using Rgb = std::array<std::uint8_t, 3>;

// Seven distinct colours (max_partners' default), reused cyclically beyond; none of
// them is used by any other element of the picture.
Rgb bev_partner_colour(size_t partner_index);

// The picture: grid.cols() x (grid.rows() + legend strip) RGB.
Image render_bev(const BevPicture& pic);
void write_bev_png(const std::string& path, const BevPicture& pic);

}  // namespace coopsim::jobs
