// sim_bridge world -> raycast scene input (see world_scene.hpp).
#include "coopsim/agent/world_scene.hpp"

#include <limits>

#include "coopsim/common/error.hpp"

namespace coopsim::agent {

raycast::StaticWorld to_scene_input(const sim_bridge::StaticWorld& world) {
  raycast::StaticWorld scene;
  scene.ground.reserve(world.road.size());
  for (const auto& surface : world.road) {
    // Lanes and junctions are both drivable surface: the lidar labels them road.
    scene.ground.push_back({surface.outline, 0.0, SemanticLabel::kRoad, surface.id});
  }
  // Markings as their painted outlines (dashes already cut by sim_bridge), so the
  // lidar's lane-marking points and the lane mask come from the same paint.
  for (auto& outline : world.marking_polygons()) {
    scene.marking_polygons.push_back({std::move(outline), 0.0, SemanticLabel::kLaneMarking});
  }
  scene.buildings.reserve(world.buildings.size());
  for (const auto& b : world.buildings) {
    if (b.height_m <= 0.0) continue;  // a footprint without height casts nothing
    scene.buildings.push_back({b.outline, b.height_m, 0.0, b.id});
  }
  return scene;
}

void InstanceIds::observe(const sim_bridge::WorldState& world) {
  for (const auto& v : world.vehicles) id_of(v.id);
}

std::int32_t InstanceIds::id_of(const std::string& sumo_id) {
  const auto it = ids_.find(sumo_id);
  if (it != ids_.end()) return it->second;
  if (ids_.size() >= static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw Error("InstanceIds", "more vehicles than int32 instance ids");
  }
  const auto id = static_cast<std::int32_t>(ids_.size());
  ids_.emplace(sumo_id, id);
  names_.push_back(sumo_id);
  return id;
}

const std::string* InstanceIds::sumo_id(std::int32_t instance) const {
  if (instance < 0 || static_cast<std::size_t>(instance) >= names_.size()) return nullptr;
  return &names_[static_cast<std::size_t>(instance)];
}

std::int32_t InstanceIds::find(const std::string& sumo_id) const {
  const auto it = ids_.find(sumo_id);
  return it == ids_.end() ? -1 : it->second;
}

std::vector<raycast::VehicleInstance> vehicle_instances(const sim_bridge::WorldState& world,
                                                        InstanceIds& ids,
                                                        raycast::VehicleShape shape) {
  std::vector<raycast::VehicleInstance> out;
  out.reserve(world.vehicles.size());
  for (const auto& v : world.vehicles) out.push_back({v.box, ids.id_of(v.id), shape});
  return out;
}

raycast::VehicleShape parse_vehicle_shape(const std::string& name, const std::string& option) {
  if (name == "box") return raycast::VehicleShape::kBox;
  if (name == "car") return raycast::VehicleShape::kCar;
  throw UsageError(option, "unknown vehicle shape '" + name + "' (box, car)");
}

const char* vehicle_shape_name(raycast::VehicleShape shape) {
  return shape == raycast::VehicleShape::kCar ? "car" : "box";
}

}  // namespace coopsim::agent
