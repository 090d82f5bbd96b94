#pragma once
// The closed-loop longitudinal planner of a CAV: a pure function of what the CAV
// *perceives* (predicted boxes in its sensor frame), its speed and its target speed.
//
// Lead object: the nearest predicted box whose centre is ahead (x > 0) inside the lane
// corridor |y| < corridor_half_width_m. Gap s = box rear (x - l/2) minus the distance
// from the sensor to the ego's front bumper. Acceleration (IDM-like, no lead speed is
// perceived, so the desired gap is s0 + v T as specified):
//   a = a_max [1 - (v / v0)^delta - (s* / s)^2],  s* = s0 + v T   (no lead: s* term 0)
// limited to [-max_decel, a_max]; a gap <= 0 brakes at max_decel. The commanded speed
// is v + a dt, never negative. A perception miss therefore means no braking: that is
// the point of the closed loop.
#include <vector>

#include "coopsim/common/bev_box.hpp"

namespace coopsim::agent {

struct PlannerConfig {
  double corridor_half_width_m = 1.6;  // half a 3.2 m lane
  double lookahead_m = 80.0;           // boxes farther ahead are ignored
  double min_gap_m = 2.0;              // s0
  double time_headway_s = 1.5;         // T
  double max_accel_mps2 = 2.0;         // a_max
  double max_decel_mps2 = 8.0;         // braking limit
  double accel_exponent = 4.0;         // delta
  void validate() const;               // throws coopsim::Error("PlannerConfig", ...)
};

struct PlannerInput {
  double speed_mps = 0.0;         // current speed, >= 0
  double target_speed_mps = 0.0;  // lane limit or desired speed, > 0
  double front_offset_m = 0.0;    // sensor to front bumper along x
  double step_s = 0.1;
  std::vector<BevBox> perceived;  // sensor frame
};

struct PlannerOutput {
  double speed_mps = 0.0;  // commanded, >= 0
  double accel_mps2 = 0.0;
  int lead_index = -1;  // into perceived; -1 = free road
  double gap_m = -1.0;  // to the lead; -1 without one
};

PlannerOutput plan_speed(const PlannerInput& in, const PlannerConfig& config = {});

}  // namespace coopsim::agent
