#pragma once
// The static world of a scenario: road surface, lane markings and buildings as plain
// 2D data in the world frame (x east, y north, metres), with a spatial index for
// queries around a pose. The lidar scene triangulates these outlines; the
// segmentation masks rasterise them. No Embree, torch or DDS types here.
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"
#include "coopsim/sim_bridge/net_model.hpp"
#include "coopsim/sim_bridge/poly_model.hpp"
#include "coopsim/sim_bridge/spatial_index.hpp"

namespace coopsim::sim_bridge {

enum class SurfaceKind { kLane, kJunction };

// A piece of drivable surface: a lane buffered by its width, or a junction shape.
// Lane outlines are simple polygons (a lane whose outline would fold is split into
// convex pieces sharing its id), so they can be triangulated and filled directly.
struct SurfacePolygon {
  SurfaceKind kind = SurfaceKind::kLane;
  std::string id;             // lane or junction id
  std::vector<Vec2> outline;  // closed implicitly
};

enum class MarkingKind { kLaneBoundary, kEdgeLine };

// A painted line: its centre polyline; dashed lines are split into dashes here
// (`dashes`), so every consumer paints the same paint.
struct LaneMarking {
  MarkingKind kind = MarkingKind::kEdgeLine;
  std::string edge_id;
  bool dashed = false;
  std::vector<Vec2> line;                 // full centre line
  std::vector<std::vector<Vec2>> dashes;  // painted pieces (one piece when solid)
};

struct StaticWorldConfig {
  double dash_on_m = 3.0, dash_off_m = 6.0;  // urban German/EU dash pattern
  double marking_width_m = 0.15;             // paint width (outlines of markings)
  double index_cell_m = 20.0;
  PolyConfig poly;
  void validate() const;  // throws coopsim::Error naming the field
};

struct StaticWorld {
  RoadNet net;
  std::vector<Building> buildings;
  int ignored_polygons = 0;
  std::vector<std::string> warnings;
  std::vector<std::string> skipped_buildings;  // ids of the building polygons left out
  std::vector<SurfacePolygon> road;
  std::vector<LaneMarking> markings;
  StaticWorldConfig config;

  // Items near a point: indices into road, markings, buildings.
  struct Nearby {
    std::vector<int> road, markings, buildings;
  };
  Nearby near(Vec2 centre, double radius_m) const;
  // Drivable surface (lanes of passenger-permitting edges and junctions) at p.
  bool on_road(Vec2 p) const;
  // Painted outline polygons of the markings near a point (for lidar labels).
  std::vector<std::vector<Vec2>> marking_polygons(const std::vector<int>& marking_ids) const;
  std::vector<std::vector<Vec2>> marking_polygons() const;  // every marking
  Bbox bounds() const;

  SpatialIndex road_index{20.0}, marking_index{20.0}, building_index{20.0};
};

// Derives surfaces and markings from a net and buildings and indexes them. Building
// polygons the reader skipped are logged once (spdlog warning: count, first ids).
StaticWorld build_static_world(RoadNet net, PolyData polys, const StaticWorldConfig& config = {});
// Net plus any number of polygon files.
StaticWorld load_static_world(const std::string& net_path,
                              const std::vector<std::string>& poly_paths,
                              const StaticWorldConfig& config = {});
// Finds <net-file> and <additional-files> (comma/space separated, relative to the
// .sumocfg) and loads them; additional files without polygons simply add nothing.
StaticWorld static_world_from_sumocfg(const std::string& sumocfg_path,
                                      const StaticWorldConfig& config = {});

// Buffers a polyline by half_width_m each side (mitred joins): a lane's outline.
std::vector<Vec2> buffer_polyline(const std::vector<Vec2>& line, double half_width_m);
// The same area as simple convex pieces (a rectangle per segment, bevel wedges at the
// joints): used where the mitred outline would fold (a turn tighter than the half
// width, e.g. SUMO's internal lanes at a grid corner).
std::vector<std::vector<Vec2>> buffer_polyline_pieces(const std::vector<Vec2>& line,
                                                      double half_width_m);
// The polyline shifted sideways (positive = left of the direction of travel).
std::vector<Vec2> offset_polyline(const std::vector<Vec2>& line, double offset_m);
// Pieces of a polyline: on_m painted, off_m gap, starting with paint.
std::vector<std::vector<Vec2>> dash_polyline(const std::vector<Vec2>& line, double on_m,
                                             double off_m);

}  // namespace coopsim::sim_bridge
