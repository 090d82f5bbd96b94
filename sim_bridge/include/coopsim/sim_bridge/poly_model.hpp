#pragma once
// Buildings from SUMO polygon files (`.poly.xml`, additional files): footprints in the
// world frame plus an extrusion height. Other polygons are counted and ignored.
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge {

struct Building {
  std::string id, type;
  std::vector<Vec2> outline;  // simple polygon, counter-clockwise, not closed
  double height_m = 0.0;
};

// Height rules for buildings whose file gives no `height` param.
struct PolyConfig {
  double metres_per_level = 3.0;        // building:levels * this
  double default_height_m = 9.0;        // type "building" without any height hint
  double default_house_height_m = 6.0;  // types building.house / .detached / .garage...
};

struct PolyData {
  std::vector<Building> buildings;
  int ignored_polygons = 0;                    // polygons that are not buildings
  std::vector<std::string> warnings;           // "<file>:<line>: ..." per skipped building
  std::vector<std::string> skipped_buildings;  // their ids ("<file>:<line>" if none), in order
};

// Reads every <poly> of a SUMO additional/poly file (plain or .gz). A building with
// fewer than 3 distinct points, a self-intersecting outline or geo coordinates is
// skipped with a warning; malformed XML, bad numbers or a negative height throw
// coopsim::Error naming file and line.
PolyData read_polygons(const std::string& path, const PolyConfig& config = {});
PolyData parse_polygons(const std::string& xml_text, const std::string& origin,
                        const PolyConfig& config = {});

// Geometry helpers shared with the generator and the tests.
bool polygon_self_intersects(const std::vector<Vec2>& pts);
bool point_in_polygon(const std::vector<Vec2>& pts, Vec2 p);  // even-odd

}  // namespace coopsim::sim_bridge
