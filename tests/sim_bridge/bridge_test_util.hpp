#pragma once
// Helpers shared by the bridge tests: paths of the test scenarios, a manifest with
// chosen CAVs, and geometry on SUMO lane shapes read straight from the .net.xml.
#include <pugixml.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "coopsim/common/error.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"

namespace coopsim::sim_bridge::testing {

inline std::string scenario_path(const std::string& name) {
  return std::string(COOPSIM_SOURCE_DIR) + "/scenarios/tests/" + name;
}

// The message of the coopsim::Error `fn` throws, or "(no error)".
inline std::string message_of(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Options for the socket transport: a `sumo` child we can signal and a TraCI client
// we can query (SimBridge::client()).
inline SimBridgeOptions socket_options() {
  SimBridgeOptions o;
  o.transport = SumoTransport::kSocket;
  return o;
}

inline ScenarioManifest manifest_with_cavs(const std::string& cfg, std::vector<std::string> ids) {
  ScenarioManifest m = load_scenario(scenario_path(cfg));
  m.cavs.mode = CavMode::kIds;
  m.cavs.ids = std::move(ids);
  return m;
}

// A lane's 3D centreline as written by netconvert.
inline std::vector<Vec3> lane_shape(const std::string& lane_id) {
  pugi::xml_document doc;
  doc.load_file(scenario_path("bridge.net.xml").c_str());
  const auto lane = doc.select_node(("//lane[@id='" + lane_id + "']").c_str()).node();
  std::vector<Vec3> pts;
  std::string shape = lane.attribute("shape").value();
  std::size_t pos = 0;
  while (pos < shape.size()) {
    std::size_t end = shape.find(' ', pos);
    if (end == std::string::npos) end = shape.size();
    Vec3 p;
    std::sscanf(shape.substr(pos, end - pos).c_str(), "%lf,%lf,%lf", &p.x, &p.y, &p.z);
    pts.push_back(p);
    pos = end + 1;
  }
  return pts;
}

// Distance in the x-y plane from `p` to the polyline.
inline double distance_to_polyline_m(const std::vector<Vec3>& line, double x, double y) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double dx = line[i + 1].x - line[i].x, dy = line[i + 1].y - line[i].y;
    const double len2 = dx * dx + dy * dy;
    double t = len2 > 0 ? ((x - line[i].x) * dx + (y - line[i].y) * dy) / len2 : 0.0;
    t = std::fmin(1.0, std::fmax(0.0, t));
    best = std::fmin(best, std::hypot(x - (line[i].x + t * dx), y - (line[i].y + t * dy)));
  }
  return best;
}

// Heading (yaw, ccw from east) of the polyline segment nearest to (x, y).
inline double polyline_heading_rad(const std::vector<Vec3>& line, double x, double y) {
  double best = 1e300, heading = 0.0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const std::vector<Vec3> seg = {line[i], line[i + 1]};
    const double d = distance_to_polyline_m(seg, x, y);
    if (d < best) {
      best = d;
      heading = std::atan2(line[i + 1].y - line[i].y, line[i + 1].x - line[i].x);
    }
  }
  return heading;
}

}  // namespace coopsim::sim_bridge::testing
