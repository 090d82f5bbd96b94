#include "coopsim/agent/run_world_glue.hpp"

#include <cmath>

#include "coopsim/sim_bridge/poly_model.hpp"

namespace coopsim::agent {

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

}  // namespace coopsim::agent
