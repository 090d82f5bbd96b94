#pragma once
// The one adapter between sim_bridge's world and raycast's plain scene input:
//
//   static part:  road surfaces (lanes, junctions) -> ground polygons labelled road,
//                 painted marking outlines -> marking polygons, buildings -> extruded
//                 footprints (heights from the poly file rules);
//   per step:     every vehicle of the WorldState -> a VehicleInstance whose id is the
//                 vehicle's stable index (InstanceIds): the order in which the SUMO ids
//                 were first seen, so the same run gives the same ids every time.
//
// The instance id is also the OPV2V integer id of the dataset (CAV folders and the
// `vehicles:` keys), so lidar points, ground truth and folders agree on one number.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "coopsim/raycast/scene_input.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::agent {

// The lidar scene input of a static world. Road at z = 0 (SUMO nets here are flat;
// the terrain plane sits just below it, as raycast documents).
raycast::StaticWorld to_scene_input(const sim_bridge::StaticWorld& world);

// Stable SUMO id -> instance id (0, 1, 2, ... in first-seen order). Feed it every
// step's world (observe) so the numbering does not depend on which steps are sampled.
class InstanceIds {
 public:
  void observe(const sim_bridge::WorldState& world);
  // Assigns the next id to an unseen vehicle.
  std::int32_t id_of(const std::string& sumo_id);
  // -1 when never seen.
  std::int32_t find(const std::string& sumo_id) const;
  // The SUMO id of an instance id; nullptr when the id was never handed out.
  const std::string* sumo_id(std::int32_t instance) const;
  std::size_t size() const { return ids_.size(); }

 private:
  std::unordered_map<std::string, std::int32_t> ids_;
  std::vector<std::string> names_;  // instance id -> SUMO id
};

// Every vehicle of the step as a lidar-scene instance (order of world.vehicles), all
// with one shape (kBox: the ground-truth box itself; kCar: raycast's coarse car inside it).
std::vector<raycast::VehicleInstance> vehicle_instances(
    const sim_bridge::WorldState& world, InstanceIds& ids,
    raycast::VehicleShape shape = raycast::VehicleShape::kBox);

// "box" or "car"; anything else is a coopsim::UsageError naming `option`.
raycast::VehicleShape parse_vehicle_shape(const std::string& name, const std::string& option);
const char* vehicle_shape_name(raycast::VehicleShape shape);

}  // namespace coopsim::agent
