#pragma once
// Minimum adapter sim_bridge -> raycast for `coopsim run` (the dataset generator's
// world_scene adapter will replace it; the integrator folds the two together):
// the static world as lidar geometry, the step's vehicles as box instances, and the
// lidar's sensor pose on its vehicle.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coopsim/raycast/lidar_config.hpp"
#include "coopsim/raycast/scene_input.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::agent {

raycast::StaticWorld to_lidar_world(const sim_bridge::StaticWorld& world);

// Stable instance ids: a vehicle keeps the id it got at first sight.
class InstanceIds {
 public:
  std::int32_t of(const std::string& vehicle_id);
  const std::string* vehicle(std::int32_t instance) const;

 private:
  std::map<std::string, std::int32_t> ids_;
  std::vector<std::string> names_;
};

std::vector<raycast::VehicleInstance> vehicle_instances(const sim_bridge::WorldState& world,
                                                        InstanceIds& ids);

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
