#include "run_scene_glue.hpp"

#include <cmath>

#include "coopsim/sim_bridge/poly_model.hpp"

namespace coopsim::agent {

raycast::StaticWorld to_lidar_world(const sim_bridge::StaticWorld& world) {
  raycast::StaticWorld out;
  for (const sim_bridge::SurfacePolygon& p : world.road)
    out.ground.push_back(raycast::GroundPolygon{p.outline, 0.0, SemanticLabel::kRoad});
  for (auto& outline : world.marking_polygons())
    out.marking_polygons.push_back(
        raycast::GroundPolygon{std::move(outline), 0.0, SemanticLabel::kLaneMarking});
  for (const sim_bridge::Building& b : world.buildings)
    out.buildings.push_back(raycast::Building{b.outline, b.height_m, 0.0});
  return out;
}

std::int32_t InstanceIds::of(const std::string& vehicle_id) {
  auto it = ids_.find(vehicle_id);
  if (it != ids_.end()) return it->second;
  const auto id = static_cast<std::int32_t>(names_.size());
  ids_.emplace(vehicle_id, id);
  names_.push_back(vehicle_id);
  return id;
}

const std::string* InstanceIds::vehicle(std::int32_t instance) const {
  if (instance < 0 || static_cast<size_t>(instance) >= names_.size()) return nullptr;
  return &names_[static_cast<size_t>(instance)];
}

std::vector<raycast::VehicleInstance> vehicle_instances(const sim_bridge::WorldState& world,
                                                        InstanceIds& ids) {
  std::vector<raycast::VehicleInstance> out;
  out.reserve(world.vehicles.size());
  for (const sim_bridge::VehicleState& v : world.vehicles)
    out.push_back(raycast::VehicleInstance{v.box, ids.of(v.id)});
  return out;
}

SpeedLimits::SpeedLimits(const sim_bridge::StaticWorld& world) : world_(world) {
  for (const auto& l : world.net.lanes) lane_speed_[l.id] = l.speed_mps;
}

double SpeedLimits::at(Vec2 p, double fallback_mps) const {
  for (int i : world_.near(p, 0.5).road) {
    const sim_bridge::SurfacePolygon& s = world_.road[static_cast<size_t>(i)];
    if (s.kind != sim_bridge::SurfaceKind::kLane || !sim_bridge::point_in_polygon(s.outline, p))
      continue;
    auto it = lane_speed_.find(s.id);
    if (it != lane_speed_.end()) return it->second;
  }
  return fallback_mps;
}

Pose sensor_pose(const VehicleBox& box, const raycast::LidarConfig& lidar) {
  Pose p = box.pose;
  const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
  p.x_m += c * lidar.mount_x_m - s * lidar.mount_y_m;
  p.y_m += s * lidar.mount_x_m + c * lidar.mount_y_m;
  p.z_m += lidar.mount_z_m;
  p.pitch_rad = 0.0;
  p.roll_rad = 0.0;
  return p;
}

}  // namespace coopsim::agent
