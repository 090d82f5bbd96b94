#pragma once
// Plain geometry the lidar scene is built from. raycast knows nothing of SUMO: an
// adapter fills these from the static world (lanes, junctions, markings, buildings)
// and from the per-step vehicle list.
//
// All coordinates are in the world frame of common/geometry.hpp (x east, y north,
// z up, metres). Polygons are simple (non-convex allowed, no holes, any winding);
// a closing vertex equal to the first one is accepted and ignored.
//
// Error model: non-finite coordinates, negative heights or widths are fatal
// (coopsim::Error naming the list and index). Degenerate polygons (fewer than three
// distinct vertices or zero area) are skipped and counted in StaticSceneStats, since
// real networks contain a few of them (e.g. empty dead-end junction shapes); building
// the scene logs one warning line with their count and the first ids and reasons, as
// sim_bridge's static world does for the buildings it skips. (The ids have a default
// initializer so that brace lists without them stay warning-free.)
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"
#include "coopsim/common/point_cloud.hpp"

namespace coopsim::raycast {

// A flat surface patch at height z_m: a lane or junction area (kRoad), a sidewalk or
// grass patch (kTerrain), or a painted area (kLaneMarking).
struct GroundPolygon {
  std::vector<Vec2> outline;
  double z_m = 0.0;
  SemanticLabel label = SemanticLabel::kRoad;
  std::string id{};  // the source's id (lane, junction), for the skip warning; may be empty
};

// A painted line given as its centre polyline: one thin quad per segment, lifted
// StaticWorld::marking_lift_m above z_m, labelled kLaneMarking.
struct MarkingStrip {
  std::vector<Vec2> polyline;
  double width_m = 0.12;
  double z_m = 0.0;
};

// A building extruded from its footprint: walls from base_z_m to base_z_m + height_m
// and a flat roof.
struct Building {
  std::vector<Vec2> footprint;
  double height_m = 10.0;
  double base_z_m = 0.0;
  std::string id{};  // the source's polygon id, for the skip warning; may be empty
};

// The ground plane beyond the road: a square around everything else, labelled
// kTerrain. It sits a little below the road so that coplanar faces never fight.
struct TerrainPlane {
  bool enabled = true;
  double z_m = -0.02;
  double margin_m = 200.0;  // beyond the bounding box of all other geometry
};

struct StaticWorld {
  std::vector<GroundPolygon> ground;
  std::vector<GroundPolygon> marking_polygons;  // label forced to kLaneMarking
  std::vector<MarkingStrip> marking_strips;
  std::vector<Building> buildings;
  TerrainPlane terrain;
  double marking_lift_m = 0.005;  // markings float this far above their road
  // Embree's robust mode (RTC_SCENE_FLAG_ROBUST): no ray ever slips through a shared
  // edge of two triangles. Off by default: it cost 16% rays/s in bench_raycast, and
  // a rare slip only shows the terrain under the road (or loses one return).
  bool watertight = false;
};

// How a vehicle looks to the lidar, scaled to its box: kBox fills the box; kCar is a
// coarse car (body to 55% of the height over the full length, a 90%-wide cabin above
// it from 30% behind the front to 20% before the rear), still inside the box.
enum class VehicleShape : std::uint8_t { kBox = 0, kCar = 1 };

// One vehicle for one step: its box (common VehicleBox, centre on the ground), the
// instance id its lidar points carry (>= 0) and its shape.
struct VehicleInstance {
  VehicleBox box;
  std::int32_t instance_id = 0;
  VehicleShape shape = VehicleShape::kBox;
};

struct StaticSceneStats {
  std::size_t triangles = 0;
  std::size_t skipped_polygons = 0;  // degenerate inputs (see the error model above)
  // One entry per skipped polygon: "ground[3] ':J7_0': zero area" (list, index, id when
  // given, reason).
  std::vector<std::string> skipped;
};

}  // namespace coopsim::raycast
