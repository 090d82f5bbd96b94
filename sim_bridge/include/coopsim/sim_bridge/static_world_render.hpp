#pragma once
// A top-down picture of the whole static world (roads grey, junctions lighter,
// markings white, buildings brown) for checking a scenario by eye.
#include "coopsim/common/image.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

namespace coopsim::sim_bridge {

struct WorldRenderConfig {
  double m_per_px = 0.25;  // finer than a lane marking is wide would not help
  int max_side_px = 4096;  // m_per_px grows to keep the picture under this
  double margin_m = 10.0;
};

Image render_world(const StaticWorld& world, const WorldRenderConfig& config = {});

}  // namespace coopsim::sim_bridge
