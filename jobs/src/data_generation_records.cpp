// Building one CAV's frame record and masks (see data_generator_records.hpp).
#include "data_generation_records.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

dataset::FrameRecord make_frame_record(const sim_bridge::WorldState& world, LidarFrame& frame,
                                       std::size_t k, InstanceIds& ids,
                                       const raycast::LidarConfig& lidar, double gt_range_m) {
  const int cav_index = frame.sensors[k];
  const auto& cav = world.vehicles[static_cast<std::size_t>(cav_index)];
  dataset::FrameRecord r;
  r.cav_id = frame.sensor_ids[k];
  r.cav_sumo_id = cav.id;
  r.frame = static_cast<int>(world.step);
  r.time_s = world.sim_time_s;
  r.ego_pose = cav.box.pose;
  r.lidar_pose = sensor_pose(cav.box, lidar);
  r.ego_speed_mps = cav.speed_mps;
  const double range2 = gt_range_m * gt_range_m;
  for (std::size_t i = 0; i < world.vehicles.size(); ++i) {
    if (static_cast<int>(i) == cav_index) continue;  // the ego is true_ego_pos, not an object
    const auto& v = world.vehicles[i];
    const double dx = v.box.pose.x_m - cav.box.pose.x_m, dy = v.box.pose.y_m - cav.box.pose.y_m;
    if (dx * dx + dy * dy > range2) continue;
    dataset::ObjectRecord o;
    o.id = ids.id_of(v.id);
    o.sumo_id = v.id;
    o.box = v.box;
    o.speed_mps = v.speed_mps;
    o.visible_points = frame.visible_to(k, static_cast<std::int32_t>(o.id));  // this CAV's lidar
    r.objects.push_back(std::move(o));
  }
  r.cloud = std::move(frame.clouds[k]);
  return r;
}

dataset::FrameMasks make_frame_masks(const sim_bridge::StaticWorld& static_world,
                                     const sim_bridge::WorldState& world, int cav_index,
                                     const Pose& lidar_pose, const sim_bridge::SegConfig& seg) {
  // Only vehicles that can reach the square (half diagonal plus a long vehicle).
  const double reach_m = seg.extent_m * 0.7072 + 20.0;
  std::vector<VehicleBox> boxes;
  for (std::size_t i = 0; i < world.vehicles.size(); ++i) {
    if (static_cast<int>(i) == cav_index) continue;
    const auto& b = world.vehicles[i].box;
    if (std::hypot(b.pose.x_m - lidar_pose.x_m, b.pose.y_m - lidar_pose.y_m) > reach_m) continue;
    boxes.push_back(b);
  }
  const sim_bridge::SegMasks m = sim_bridge::render_seg_masks(static_world, lidar_pose, boxes, seg);
  return {m.road.to_image(), m.lane.to_image(), m.vehicle.to_image()};
}

dataset::LidarProtocol lidar_protocol(const raycast::LidarConfig& lidar, double step_s) {
  dataset::LidarProtocol p;
  p.channels = lidar.channels();
  p.range_m = lidar.range_max_m;
  p.upper_fov_deg = lidar.elevations_deg.front();
  p.lower_fov_deg = lidar.elevations_deg.back();
  p.rotation_frequency_hz = 1.0 / step_s;  // one full sweep per step
  p.points_per_second = static_cast<int>(std::lround(lidar.rays_per_sweep() / step_s));
  p.mount_height_m = lidar.mount_z_m;
  return p;
}

std::string lidar_config_json(const raycast::LidarConfig& lidar) {
  const nlohmann::json j = {
      {"elevations_deg", lidar.elevations_deg},
      {"azimuth_steps", lidar.azimuth_steps},
      {"range_max_m", lidar.range_max_m},
      {"mount_m", {lidar.mount_x_m, lidar.mount_y_m, lidar.mount_z_m}},
      {"range_noise_sigma_m", lidar.range_noise_sigma_m},
      {"drop_probability", lidar.drop_probability},
      {"intensity_decay_per_m", lidar.intensity_decay_per_m},
  };
  return j.dump();
}

}  // namespace coopsim::jobs
