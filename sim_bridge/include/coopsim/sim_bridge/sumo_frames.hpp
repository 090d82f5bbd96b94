#pragma once
// The one place that converts SUMO's vehicle pose to coopsim's frame
// (common/geometry.hpp: x east, y north, z up; yaw counter-clockwise from east).
//
// SUMO reports (TraCI 0x39, 0x43, 0x36):
//   position: the centre of the FRONT BUMPER, in the net's Cartesian frame (metres);
//   angle:    degrees CLOCKWISE from NORTH (0 = north, 90 = east); on a curve SUMO
//             takes the direction from the back position to the front position, so
//             the box centre is the midpoint of that chord;
//   slope:    degrees, positive when the vehicle points uphill.
// Hence
//   yaw_rad   = wrap(pi/2 - angle_deg * pi/180)
//   pitch_rad = slope_deg * pi/180
//   centre    = front - (length/2) * (cos(yaw) cos(pitch), sin(yaw) cos(pitch), sin(pitch))
#include <cmath>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge {

inline double sumo_angle_to_yaw_rad(double angle_deg) {
  return wrap_angle_rad(kPi / 2.0 - deg_to_rad(angle_deg));
}

inline double yaw_rad_to_sumo_angle(double yaw_rad) {
  double a = 90.0 - rad_to_deg(yaw_rad);
  a = std::fmod(a, 360.0);
  return a < 0.0 ? a + 360.0 : a;
}

// Box centre pose from SUMO's front-bumper position, angle, slope and length.
inline Pose sumo_front_to_centre(const Vec3& front, double angle_deg, double slope_deg,
                                 double length_m) {
  Pose p;
  p.yaw_rad = sumo_angle_to_yaw_rad(angle_deg);
  p.pitch_rad = deg_to_rad(slope_deg);
  const double half = 0.5 * length_m;
  const double c = std::cos(p.pitch_rad);
  p.x_m = front.x - half * std::cos(p.yaw_rad) * c;
  p.y_m = front.y - half * std::sin(p.yaw_rad) * c;
  p.z_m = front.z - half * std::sin(p.pitch_rad);
  return p;
}

}  // namespace coopsim::sim_bridge
