#include "coopsim/agent/planner.hpp"

#include <algorithm>
#include <cmath>

#include "coopsim/common/error.hpp"

namespace coopsim::agent {

void PlannerConfig::validate() const {
  auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw Error("PlannerConfig", std::string(name) + " must be a finite value > 0");
  };
  positive(corridor_half_width_m, "corridor_half_width_m");
  positive(lookahead_m, "lookahead_m");
  positive(time_headway_s, "time_headway_s");
  positive(max_accel_mps2, "max_accel_mps2");
  positive(max_decel_mps2, "max_decel_mps2");
  positive(accel_exponent, "accel_exponent");
  if (!(min_gap_m >= 0.0)) throw Error("PlannerConfig", "min_gap_m must be >= 0");
}

PlannerOutput plan_speed(const PlannerInput& in, const PlannerConfig& c) {
  if (!(in.speed_mps >= 0.0) || !(in.target_speed_mps > 0.0) || !(in.step_s > 0.0))
    throw Error("plan_speed", "speed must be >= 0, target speed and step > 0");
  PlannerOutput out;
  for (size_t i = 0; i < in.perceived.size(); ++i) {
    const BevBox& b = in.perceived[i];
    if (b.x_m <= 0.0 || std::abs(b.y_m) >= c.corridor_half_width_m || b.x_m > c.lookahead_m)
      continue;
    const double gap = b.x_m - 0.5 * b.length_m - in.front_offset_m;
    if (out.lead_index < 0 || gap < out.gap_m) {
      out.lead_index = static_cast<int>(i);
      out.gap_m = gap;
    }
  }
  const double v = in.speed_mps;
  double a = c.max_accel_mps2 * (1.0 - std::pow(v / in.target_speed_mps, c.accel_exponent));
  if (out.lead_index >= 0) {
    if (out.gap_m <= 0.0) {
      a = -c.max_decel_mps2;  // already touching what we see: brake as hard as allowed
    } else {
      const double desired = c.min_gap_m + v * c.time_headway_s;
      a -= c.max_accel_mps2 * (desired / out.gap_m) * (desired / out.gap_m);
    }
  }
  out.accel_mps2 = std::clamp(a, -c.max_decel_mps2, c.max_accel_mps2);
  out.speed_mps = std::max(0.0, v + out.accel_mps2 * in.step_s);
  // Report the acceleration actually applied (a stop cannot decelerate further).
  out.accel_mps2 = (out.speed_mps - v) / in.step_s;
  return out;
}

}  // namespace coopsim::agent
