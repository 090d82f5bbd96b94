#pragma once
// Segmentation ground truth for one ego pose: road (drivable area incl. junctions),
// lane (painted lane markings) and vehicle (rotated boxes) as BEV masks in the ego
// frame with the repo's one raster convention (common/bev_grid.hpp): cells[row][col],
// row = y (left), col = x (forward).
#include <cstdint>
#include <vector>

#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/yaml_config.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

namespace coopsim::sim_bridge {

struct SegConfig {
  // The model's input grid (common/bev_grid.hpp: 102.4 m, 256 cells of 0.4 m), the
  // one mask grid of runs, gen-data and the scorer.
  double extent_m = 102.4;    // square side, centred on the ego
  int size_px = 256;          // cells per side
  // Painted width in the mask, never thinner than a cell: 0.8 m (2 cells) so the lane
  // class is learnable; a 0.2 m line on 0.4 m cells scored IoU 0.000 for every method.
  double lane_width_m = 0.8;
  bool lane_dashed = true;    // paint dashes as dashes (false: continuous lines)
  void validate() const;      // throws coopsim::Error("SegConfig", ...)
};

// Reads a `{extent_m, size_px, lane_width_m, lane_dashed}` block (all optional, limits
// as in validate(); unknown keys rejected), e.g. the server's segmentation config.
SegConfig read_seg_config(YamlReader reader);

struct BevMask {
  BevGrid grid;
  std::vector<std::uint8_t> cells;  // [row][col], 1 = class present, 0 = not
  std::uint8_t at(int row, int col) const {
    return cells[static_cast<size_t>(row) * grid.cols() + col];
  }
  int count() const;
  // PNG orientation (image row = rows - 1 - row): 255 = present.
  Image to_image() const;
};

struct SegMasks {
  BevMask road, lane, vehicle;
};

SegMasks render_seg_masks(const StaticWorld& world, const Pose& ego,
                          const std::vector<VehicleBox>& vehicles, const SegConfig& config = {});

// A colour picture of the masks (road grey, lanes white, vehicles blue, buildings
// brown, ego red) in the same orientation as BevMask::to_image.
Image render_seg_overlay(const StaticWorld& world, const Pose& ego, const SegMasks& masks);

}  // namespace coopsim::sim_bridge
