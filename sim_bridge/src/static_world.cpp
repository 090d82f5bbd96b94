// Static world assembly: surfaces and markings derived from the net, buildings from
// polygon files, one spatial index per item kind.
#include "coopsim/sim_bridge/static_world.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>

#include "coopsim/common/error.hpp"
#include "coopsim/common/file_size_cap.hpp"
#include "coopsim/common/safe_name.hpp"
#include "coopsim/sim_bridge/net_version.hpp"
#include "net_xml.hpp"

namespace fs = std::filesystem;

namespace coopsim::sim_bridge {

namespace {

bool pedestrian_function(const std::string& f) {
  return f == "crossing" || f == "walkingarea";
}

void add_markings(const RoadNet& net, const NetEdge& e, const StaticWorldConfig& cfg,
                  std::vector<LaneMarking>& out) {
  std::vector<const NetLane*> lanes;
  for (int li : e.lanes) {
    if (net.lanes[li].drivable()) lanes.push_back(&net.lanes[li]);
  }
  if (lanes.empty()) return;
  auto push = [&](MarkingKind kind, bool dashed, std::vector<Vec2> line) {
    LaneMarking m;
    m.kind = kind;
    m.edge_id = e.id;
    m.dashed = dashed;
    m.line = std::move(line);
    if (dashed) {
      m.dashes = dash_polyline(m.line, cfg.dash_on_m, cfg.dash_off_m);
    } else {
      m.dashes = {m.line};
    }
    out.push_back(std::move(m));
  };
  // Lane 0 is the rightmost: its right side is the kerb line, the last lane's left
  // side the centre/left edge line; the lines between lanes of one edge are dashed.
  push(MarkingKind::kEdgeLine, false,
       offset_polyline(lanes.front()->shape, -0.5 * lanes.front()->width_m));
  for (size_t i = 0; i + 1 < lanes.size(); ++i) {
    push(MarkingKind::kLaneBoundary, true,
         offset_polyline(lanes[i]->shape, 0.5 * lanes[i]->width_m));
  }
  push(MarkingKind::kEdgeLine, false,
       offset_polyline(lanes.back()->shape, 0.5 * lanes.back()->width_m));
}

}  // namespace

void StaticWorldConfig::validate() const {
  if (!(dash_on_m > 0.0 && dash_on_m <= 100.0))
    throw Error("StaticWorldConfig.dash_on_m", "must be in (0, 100] m");
  if (!(dash_off_m >= 0.0 && dash_off_m <= 100.0))
    throw Error("StaticWorldConfig.dash_off_m", "must be in [0, 100] m");
  if (!(marking_width_m > 0.0 && marking_width_m <= 2.0)) {
    throw Error("StaticWorldConfig.marking_width_m", "must be in (0, 2] m");
  }
  if (!(index_cell_m >= 1.0 && index_cell_m <= 1000.0)) {
    throw Error("StaticWorldConfig.index_cell_m", "must be in [1, 1000] m");
  }
}

namespace {

// One line for every consumer of the world (run, gen-data, lidar, world render): the
// lidar and the masks lack these buildings. `coopsim world render` also lists each.
void log_skipped_buildings(const std::vector<std::string>& ids) {
  if (ids.empty()) return;
  constexpr std::size_t kShown = 5;
  std::string shown;
  for (std::size_t i = 0; i < ids.size() && i < kShown; ++i)
    shown += (i ? ", " : "") + printable_text(ids[i]);
  if (ids.size() > kShown) shown += ", ...";
  spdlog::warn(
      "static world: {} building polygon(s) skipped (fewer than 3 distinct points, "
      "self-intersecting, zero area or geo coordinates), not in the lidar scene or the "
      "masks: {}",
      ids.size(), shown);
}

}  // namespace

StaticWorld build_static_world(RoadNet net, PolyData polys, const StaticWorldConfig& config) {
  config.validate();
  StaticWorld w;
  w.config = config;
  w.net = std::move(net);
  w.buildings = std::move(polys.buildings);
  w.ignored_polygons = polys.ignored_polygons;
  w.warnings = std::move(polys.warnings);
  w.skipped_buildings = std::move(polys.skipped_buildings);
  log_skipped_buildings(w.skipped_buildings);
  w.road_index = SpatialIndex(config.index_cell_m);
  w.marking_index = SpatialIndex(config.index_cell_m);
  w.building_index = SpatialIndex(config.index_cell_m);

  for (const NetEdge& e : w.net.edges) {
    if (pedestrian_function(e.function)) continue;
    for (int li : e.lanes) {
      const NetLane& l = w.net.lanes[li];
      if (!l.drivable()) continue;
      std::vector<Vec2> outline = buffer_polyline(l.shape, 0.5 * l.width_m);
      if (!polygon_self_intersects(outline)) {
        w.road.push_back({SurfaceKind::kLane, l.id, std::move(outline)});
        continue;
      }
      for (auto& piece : buffer_polyline_pieces(l.shape, 0.5 * l.width_m)) {
        w.road.push_back({SurfaceKind::kLane, l.id, std::move(piece)});
      }
    }
    if (e.function.empty()) add_markings(w.net, e, config, w.markings);
  }
  for (const NetJunction& j : w.net.junctions) {
    if (j.type == "internal" || j.shape.size() < 3) continue;
    if (polygon_self_intersects(j.shape)) {
      w.warnings.push_back(w.net.path + ": junction '" + j.id +
                           "' shape intersects itself (kept, filled even-odd)");
    }
    w.road.push_back({SurfaceKind::kJunction, j.id, j.shape});
  }
  for (size_t i = 0; i < w.road.size(); ++i) {
    w.road_index.insert(static_cast<int>(i), Bbox::of(w.road[i].outline));
  }
  for (size_t i = 0; i < w.markings.size(); ++i) {
    w.marking_index.insert(static_cast<int>(i), Bbox::of(w.markings[i].line));
  }
  for (size_t i = 0; i < w.buildings.size(); ++i) {
    w.building_index.insert(static_cast<int>(i), Bbox::of(w.buildings[i].outline));
  }
  return w;
}

StaticWorld::Nearby StaticWorld::near(Vec2 c, double radius_m) const {
  return {road_index.query(c, radius_m), marking_index.query(c, radius_m),
          building_index.query(c, radius_m)};
}

bool StaticWorld::on_road(Vec2 p) const {
  for (int i : road_index.query(p, 0.0)) {
    if (point_in_polygon(road[i].outline, p)) return true;
  }
  return false;
}

std::vector<std::vector<Vec2>> StaticWorld::marking_polygons(const std::vector<int>& ids) const {
  std::vector<std::vector<Vec2>> out;
  for (int i : ids) {
    for (const auto& dash : markings.at(i).dashes) {
      out.push_back(buffer_polyline(dash, 0.5 * config.marking_width_m));
    }
  }
  return out;
}

std::vector<std::vector<Vec2>> StaticWorld::marking_polygons() const {
  std::vector<int> all(markings.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return marking_polygons(all);
}

Bbox StaticWorld::bounds() const {
  std::vector<Vec2> pts;
  for (const auto& r : road) pts.insert(pts.end(), r.outline.begin(), r.outline.end());
  for (const auto& b : buildings) pts.insert(pts.end(), b.outline.begin(), b.outline.end());
  return Bbox::of(pts);
}

StaticWorld load_static_world(const std::string& net_path,
                              const std::vector<std::string>& poly_paths,
                              const StaticWorldConfig& config) {
  check_net_version(net_path);  // a newer SUMO's net fails here, not deep in the parse
  RoadNet net = read_net(net_path);
  PolyData all;
  for (const auto& p : poly_paths) {
    PolyData d = read_polygons(p, config.poly);
    all.buildings.insert(all.buildings.end(), d.buildings.begin(), d.buildings.end());
    all.ignored_polygons += d.ignored_polygons;
    all.warnings.insert(all.warnings.end(), d.warnings.begin(), d.warnings.end());
    all.skipped_buildings.insert(all.skipped_buildings.end(), d.skipped_buildings.begin(),
                                 d.skipped_buildings.end());
  }
  return build_static_world(std::move(net), std::move(all), config);
}

StaticWorld static_world_from_sumocfg(const std::string& sumocfg_path,
                                      const StaticWorldConfig& config) {
  detail::XmlFile f;
  detail::XmlFile::load_file(sumocfg_path, f);
  const pugi::xml_node root = f.doc().document_element();
  if (std::string(root.name()) != "configuration" &&
      std::string(root.name()) != "sumoConfiguration") {
    throw Error(f.where(root), "expected a SUMO configuration with root <configuration>");
  }
  const fs::path dir = fs::path(sumocfg_path).parent_path();
  auto resolve = [&](const std::string& p) {
    return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string();
  };
  const pugi::xml_node input = root.child("input");
  const pugi::xml_node net_node = input.child("net-file");
  if (!net_node || std::string(net_node.attribute("value").value()).empty()) {
    throw Error(sumocfg_path, "no <input><net-file value=...> in the configuration");
  }
  std::vector<std::string> polys;
  for (const auto& a :
       detail::split_words(input.child("additional-files").attribute("value").value())) {
    const std::string p = resolve(a);
    if (!path_exists(p))
      throw Error(f.where(input.child("additional-files")), "additional file not found: " + p);
    polys.push_back(p);
  }
  const std::string net = resolve(net_node.attribute("value").value());
  if (!path_exists(net)) throw Error(f.where(net_node), "net file not found: " + net);
  return load_static_world(net, polys, config);
}

}  // namespace coopsim::sim_bridge
