#pragma once
// The world as SUMO sees it after one step, in coopsim's frame (sumo_frames.hpp).
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge {

struct VehicleState {
  std::string id, type_id, lane_id;
  VehicleBox box;  // centre pose, length/width/height in metres
  double speed_mps = 0.0;
  bool is_cav = false;
};

// One collision SUMO detected during the step (its collision list).
struct Collision {
  std::string collider, victim;
  std::string type;  // SUMO's collision type, e.g. "collision", "frontal"
  std::string lane_id;
  double collider_speed_mps = 0.0, victim_speed_mps = 0.0;
};

struct WorldState {
  std::int64_t step = 0;  // steps done since the start (1 after the first step)
  double sim_time_s = 0.0;
  std::vector<VehicleState> vehicles;  // in SUMO's order
  std::vector<std::string> departed;   // ids that entered during this step
  std::vector<std::string> arrived;    // ids that left during this step
  std::vector<std::string> colliding;  // SUMO's colliding-vehicle ids of this step
  std::vector<Collision> collisions;   // the pairs behind `colliding`

  const VehicleState* find(const std::string& id) const {
    for (const auto& v : vehicles) {
      if (v.id == id) return &v;
    }
    return nullptr;
  }
};

}  // namespace coopsim::sim_bridge
