#pragma once
// Frames used everywhere in coopsim (SUMO-specific conversions live in sim_bridge):
//
//   world frame: right-handed, x east, y north, z up, metres; the SUMO net's own
//                Cartesian frame (the net's location offset already applied by SUMO).
//   yaw_rad:     counter-clockwise from +x (east), in (-pi, pi].
//   vehicle box: centred on the box centre (not SUMO's front bumper), length along
//                the heading, z at the ground under the centre.
//   sensor frame: x forward, y left, z up, origin at the lidar mount.
#include <cmath>

namespace coopsim {

constexpr double kPi = 3.14159265358979323846;

struct Vec2 {
  double x = 0.0, y = 0.0;
};

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};

// A rigid pose in the world frame.
struct Pose {
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;
  double yaw_rad = 0.0;    // counter-clockwise from east
  double pitch_rad = 0.0;  // positive nose-up
  double roll_rad = 0.0;
};

// Oriented vehicle box in the world frame.
struct VehicleBox {
  Pose pose;  // box centre on the ground
  double length_m = 0.0, width_m = 0.0, height_m = 0.0;
};

inline double wrap_angle_rad(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

inline double deg_to_rad(double d) { return d * kPi / 180.0; }
inline double rad_to_deg(double r) { return r * 180.0 / kPi; }

}  // namespace coopsim
