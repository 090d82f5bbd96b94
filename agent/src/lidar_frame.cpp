// One step of lidar for several sensors plus visibility counts (see lidar_frame.hpp).
#include "coopsim/agent/lidar_frame.hpp"

#include <chrono>
#include <cmath>

#include "coopsim/common/error.hpp"

namespace coopsim::agent {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

LidarFrameCaster::LidarFrameCaster(const sim_bridge::StaticWorld& world,
                                   raycast::LidarConfig config, std::uint64_t run_seed,
                                   raycast::VehicleShape shape)
    : scene_(to_scene_input(world)),
      caster_(std::move(config)),
      run_seed_(run_seed),
      shape_(shape) {}

std::vector<int> LidarFrameCaster::cav_indices(const sim_bridge::WorldState& world) {
  std::vector<int> out;
  for (std::size_t i = 0; i < world.vehicles.size(); ++i) {
    if (world.vehicles[i].is_cav) out.push_back(static_cast<int>(i));
  }
  return out;
}

LidarFrame LidarFrameCaster::cast(const sim_bridge::WorldState& world,
                                  const std::vector<int>& sensors) {
  LidarFrame frame;
  frame.step = world.step;
  frame.sensors = sensors;
  auto t0 = std::chrono::steady_clock::now();
  scene_.set_vehicles(vehicle_instances(world, ids_, shape_));
  frame.scene_update_s = seconds_since(t0);

  std::vector<raycast::SensorRequest> requests;
  requests.reserve(sensors.size());
  for (const int i : sensors) {
    if (i < 0 || static_cast<std::size_t>(i) >= world.vehicles.size()) {
      throw Error("LidarFrameCaster::cast",
                  "sensor index " + std::to_string(i) + " outside the step's " +
                      std::to_string(world.vehicles.size()) + " vehicles");
    }
    const auto& v = world.vehicles[static_cast<std::size_t>(i)];
    const std::int32_t id = ids_.id_of(v.id);
    frame.sensor_ids.push_back(id);
    requests.push_back({v.box, raycast::sweep_seed(run_seed_, id, world.step)});
  }
  t0 = std::chrono::steady_clock::now();
  caster_.cast(scene_, requests, frame.clouds);
  frame.raycast_s = seconds_since(t0);

  frame.sensor_visible_points.resize(frame.clouds.size());
  for (std::size_t k = 0; k < frame.clouds.size(); ++k) {
    for (const std::int32_t inst : frame.clouds[k].instance) {
      if (inst == kNoInstance) continue;
      ++frame.visible_points[inst];
      ++frame.sensor_visible_points[k][inst];
    }
  }
  return frame;
}

}  // namespace coopsim::agent
