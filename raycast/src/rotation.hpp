#pragma once
// Rotation of a Pose (yaw about z, then pitch nose-up, then roll), shared by the
// vehicle instance transforms and the sensor frames so that both agree exactly.
#include <array>
#include <cmath>

#include "coopsim/common/geometry.hpp"

namespace coopsim::raycast {

// Row-major 3x3: world = R * local. R = Rz(yaw) * Ry(-pitch) * Rx(roll); Ry(-pitch)
// because a positive pitch lifts the nose (+x) towards +z.
inline std::array<double, 9> pose_rotation(const Pose& p) {
  const double cy = std::cos(p.yaw_rad), sy = std::sin(p.yaw_rad);
  const double cp = std::cos(p.pitch_rad), sp = std::sin(p.pitch_rad);
  const double cr = std::cos(p.roll_rad), sr = std::sin(p.roll_rad);
  // Rz * Ry(-pitch): columns of the pitched frame, then roll about its x axis.
  return {cy * cp,
          -sy * cr - cy * sp * sr,
          sy * sr - cy * sp * cr,
          sy * cp,
          cy * cr - sy * sp * sr,
          -cy * sr - sy * sp * cr,
          sp,
          cp * sr,
          cp * cr};
}

}  // namespace coopsim::raycast
