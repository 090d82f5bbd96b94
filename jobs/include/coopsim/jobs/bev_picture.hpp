#pragma once
// A BEV picture of one CAV at one step for a person to read: a caption strip on top
// (step, sim time, method, ego, partners used, the scorer's counts), the BEV area in
// bev_grid.hpp's PNG orientation (ego looks right) and a legend strip below. The BEV
// area is drawn in metres at px_per_m (10 px/m: 1024 px for the 102.4 m default),
// independent of the model's grid resolution:
//   - the road and lane markings of the map as a dark underlay;
//   - the communication range as a dashed circle around the ego;
//   - the ego's points (near white) and each used partner's points in the ego frame in a
//     colour of its own (bev_partner_colour(i), i = order of `partners`), ground returns
//     in a dim shade of it, and a marker with the partner's id at its lidar (on the
//     border, with its distance, when outside);
//   - ground-truth boxes (green, dark green when no lidar saw them) and predicted boxes
//     (red, with their score);
//   - a 10 m scale bar.
// Only the partners whose messages the agent used belong in `partners`: with none, the
// picture has no partner-coloured pixel at all (the legend lists only those used).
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
  Vec2 lidar_m;      // the partner's lidar in the ego's sensor frame
};

struct BevPicture {
  BevGrid area;            // what is shown (metres, ego frame); only its extent is used
  double px_per_m = 10.0;  // picture scale, in [1, 40]
  BevGrid map_grid;        // grid of map_labels
  std::vector<std::uint8_t> map_labels;  // SegClass label per cell (road, lane); may be empty
  std::string ego_id;
  const PointCloud* ego_cloud = nullptr;
  std::vector<BevPartnerCloud> partners;
  std::vector<server::GtBox> gt;
  std::vector<BevBox> predicted;
  double comm_range_m = 0.0;  // the dashed circle; 0: none
  // Caption.
  std::int64_t step = 0;
  double sim_time_s = 0.0;
  std::string method;
};

using Rgb = std::array<std::uint8_t, 3>;

// Seven distinct colours (max_partners' default), reused cyclically beyond; none of
// them is used by any other element of the picture.
Rgb bev_partner_colour(size_t partner_index);
// The shade of an agent's colour for its ground returns (road, lane marking, terrain),
// 45 % of the way from the background: the rings stay readable without hiding the rest.
Rgb bev_ground_shade(Rgb rgb);
// Colours of the other elements, for readers of the picture (and its tests).
constexpr Rgb kBevEgoColour{235, 235, 235}, kBevGtColour{40, 220, 40},
    kBevGtUnseenColour{20, 110, 20}, kBevPredColour{240, 40, 40}, kBevBackground{8, 8, 12},
    kBevRoadColour{36, 36, 42}, kBevLaneColour{75, 75, 84};

// Where things land in the picture: the caption strip is rows [0, bev_top), the BEV
// area rows [bev_top, bev_top + bev_height), the legend strip the rest.
struct BevLayout {
  BevGrid area;
  double px_per_m = 10.0;
  int width = 0, height = 0, bev_top = 0, bev_height = 0;
  Vec2 to_px(double x_m, double y_m) const {
    return {(x_m - area.x_min_m) * px_per_m, bev_top + (area.y_max_m - y_m) * px_per_m};
  }
};
BevLayout bev_layout(const BevPicture& pic);

// The picture (RGB, bev_layout(pic)'s size). Throws coopsim::Error on px_per_m out of
// range or an empty area.
Image render_bev(const BevPicture& pic);
void write_bev_png(const std::string& path, const BevPicture& pic);

}  // namespace coopsim::jobs
