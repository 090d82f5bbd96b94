#pragma once
// What `coopsim run` needs of the world beyond world_scene.hpp's lidar adapter: the
// speed limit under a vehicle (for the planner) and the lidar's pose on its vehicle.
#include <map>
#include <string>

#include "coopsim/common/geometry.hpp"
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

// World pose of the lidar mounted on `box` (yaw only; z above the box's ground).
Pose sensor_pose(const VehicleBox& box, const raycast::LidarConfig& lidar);

}  // namespace coopsim::agent
