#pragma once
// Small scenes and exact lidar configs shared by the raycast tests.
#include <cmath>
#include <vector>

#include "coopsim/raycast/lidar_caster.hpp"
#include "coopsim/raycast/lidar_scene.hpp"

namespace coopsim::raycast::test {

// A lidar without noise or drop-off, so ranges are exact.
inline LidarConfig exact_config(LidarConfig c = LidarConfig{}) {
  c.range_noise_sigma_m = 0.0;
  c.drop_probability = 0.0;
  return c;
}

// Only the terrain plane, at z = 0.
inline StaticWorld flat_world(double z_m = 0.0) {
  StaticWorld w;
  w.terrain.z_m = z_m;
  w.terrain.margin_m = 1000.0;
  return w;
}

inline Building box_building(double x0, double y0, double x1, double y1, double h) {
  Building b;
  b.footprint = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  b.height_m = h;
  return b;
}

// A flat world closed by four tall walls `d` metres away: every ray of a lidar at
// the origin returns.
inline StaticWorld enclosed_world(double d = 40.0) {
  StaticWorld w = flat_world();
  const double t = 1.0, h = 200.0;
  w.buildings = {box_building(-d - t, -d - t, d + t, -d, h),
                 box_building(-d - t, d, d + t, d + t, h), box_building(-d - t, -d, -d, d, h),
                 box_building(d, -d, d + t, d, h)};
  return w;
}

inline VehicleBox car_at(double x, double y, double yaw_rad = 0.0) {
  VehicleBox b;
  b.pose.x_m = x, b.pose.y_m = y, b.pose.yaw_rad = yaw_rad;
  b.length_m = 4.0, b.width_m = 2.0, b.height_m = 1.5;
  return b;
}

inline SensorRequest sensor_on(const VehicleBox& ego, std::uint64_t seed = 1) {
  SensorRequest s;
  s.ego = ego;
  s.seed = seed;
  return s;
}

inline PointCloud cast_one(const LidarScene& scene, const LidarCaster& caster,
                           const SensorRequest& s) {
  std::vector<PointCloud> out;
  caster.cast(scene, {s}, out);
  return out.at(0);
}

inline double range_of(const PointCloud& c, std::size_t i) {
  return std::sqrt(double(c.x[i]) * c.x[i] + double(c.y[i]) * c.y[i] + double(c.z[i]) * c.z[i]);
}

// Index of the point of `ring` at azimuth step 0 (straight ahead), or -1.
inline long forward_point(const PointCloud& c, int ring) {
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c.ring[i] == ring && std::abs(c.y[i]) < 1e-4f && c.x[i] > 0.0f) return long(i);
  }
  return -1;
}

}  // namespace coopsim::raycast::test
