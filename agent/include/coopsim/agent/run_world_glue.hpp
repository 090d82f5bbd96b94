#pragma once
// What `coopsim run` needs of the world beyond world_scene.hpp's lidar adapter: the
// speed limit under a vehicle (for the planner).
#include <map>
#include <string>

#include "coopsim/common/geometry.hpp"
#include "coopsim/raycast/lidar_caster.hpp"
#include "coopsim/raycast/lidar_config.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

namespace coopsim::agent {

// The speed limit where a vehicle is: the lane whose surface contains `p` (lanes of
// the static world), else `fallback_mps` (junctions). Geometric, so an agent process
// that only gets coopsim_world (no lane ids) finds the same value as the embedded run.
class SpeedLimits {
 public:
  explicit SpeedLimits(const sim_bridge::StaticWorld& world);
  double at(Vec2 p, double fallback_mps = 13.89) const;

 private:
  const sim_bridge::StaticWorld& world_;
  std::map<std::string, double> lane_speed_;
};

// The lidar's pose on its vehicle: raycast::sensor_pose (lidar_caster.hpp), the one
// mount transform.
using raycast::sensor_pose;

}  // namespace coopsim::agent
