#pragma once
// One step of lidar for a set of vehicles (normally every CAV): the scene is updated
// with the step's vehicles, all sensors are cast in one parallel pass (raycast's
// multi-sensor cast), and the visibility of every vehicle is counted:
//
//   visible_points[instance]        = number of points of ANY of the cast sensors that
//                                     hit that vehicle (0: no cast lidar sees it);
//   sensor_visible_points[k][inst]  = the same count for sensor k's own cloud only: what
//                                     that CAV's lidar saw (the dataset's per-CAV record,
//                                     from which a scene's ground truth is the union over
//                                     the CAVs of the scene, dataset/scene_ground_truth.hpp).
//
// A sensor never sees its own vehicle (raycast masks the ego box), so a CAV's own
// count comes only from the other sensors. Noise seeds: sweep_seed(run_seed,
// instance id, step), so a frame is a pure function of the run seed and the world.
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "coopsim/agent/world_scene.hpp"
#include "coopsim/common/point_cloud.hpp"
#include "coopsim/raycast/lidar_caster.hpp"
#include "coopsim/raycast/lidar_config.hpp"
#include "coopsim/raycast/lidar_scene.hpp"

namespace coopsim::agent {

struct LidarFrame {
  std::int64_t step = 0;
  std::vector<int> sensors;              // indices into world.vehicles, in request order
  std::vector<std::int32_t> sensor_ids;  // their instance ids
  std::vector<PointCloud> clouds;        // one per sensor, sensor frame
  std::unordered_map<std::int32_t, std::int64_t> visible_points;  // absent = 0
  std::vector<std::unordered_map<std::int32_t, std::int64_t>> sensor_visible_points;
  double scene_update_s = 0.0, raycast_s = 0.0;

  std::int64_t visible(std::int32_t instance) const { return count_of(visible_points, instance); }
  // Points of sensor k (index into `sensors`) on `instance`.
  std::int64_t visible_to(std::size_t k, std::int32_t instance) const {
    return count_of(sensor_visible_points.at(k), instance);
  }

 private:
  static std::int64_t count_of(const std::unordered_map<std::int32_t, std::int64_t>& counts,
                               std::int32_t instance) {
    const auto it = counts.find(instance);
    return it == counts.end() ? 0 : it->second;
  }
};

// The origin of a vehicle's cloud: raycast::sensor_pose, the one mount transform.
using raycast::sensor_pose;

class LidarFrameCaster {
 public:
  LidarFrameCaster(const sim_bridge::StaticWorld& world, raycast::LidarConfig config,
                   std::uint64_t run_seed,
                   raycast::VehicleShape shape = raycast::VehicleShape::kBox);

  // Call every step (cheap): keeps instance ids independent of the sampling.
  void observe(const sim_bridge::WorldState& world) { ids_.observe(world); }
  // Casts the vehicles world.vehicles[i] for i in `sensors`.
  LidarFrame cast(const sim_bridge::WorldState& world, const std::vector<int>& sensors);
  // Indices of world.vehicles that are CAVs.
  static std::vector<int> cav_indices(const sim_bridge::WorldState& world);

  InstanceIds& ids() { return ids_; }
  const raycast::LidarConfig& config() const { return caster_.config(); }
  const raycast::StaticSceneStats& scene_stats() const { return scene_.stats(); }

 private:
  raycast::LidarScene scene_;
  raycast::LidarCaster caster_;
  std::uint64_t run_seed_;
  raycast::VehicleShape shape_;
  InstanceIds ids_;
};

}  // namespace coopsim::agent
