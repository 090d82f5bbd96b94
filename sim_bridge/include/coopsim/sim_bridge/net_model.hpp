#pragma once
// The road network of a SUMO `.net.xml` as plain data (world frame, metres): what the
// static world, the lidar scene and the masks are built from. No SUMO process needed.
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge {

struct NetLane {
  std::string id, edge_id;
  int index = 0;            // 0 = rightmost lane of its edge
  std::vector<Vec2> shape;  // centre line in driving direction, >= 2 points
  double width_m = 3.2;     // SUMO's default lane width when the attribute is absent
  double speed_mps = 13.89;
  bool internal = false;                     // a junction-internal lane (edge function="internal")
  std::vector<std::string> allow, disallow;  // vehicle classes; both empty = all
  // SUMO's permission rule: `allow` wins when given, else everything not disallowed.
  bool allows(const std::string& vclass) const;
  bool drivable() const { return allows("passenger"); }
};

struct NetEdge {
  std::string id, from, to;  // from/to: junction ids (empty for internal edges)
  std::string function;      // "" (normal), internal, crossing, walkingarea, connector
  std::vector<int> lanes;    // indices into RoadNet::lanes, ordered by lane index
};

struct NetJunction {
  std::string id, type;
  Vec2 pos;
  std::vector<Vec2> shape;  // may be empty (internal junctions, dead ends)
};

// The net's <location>: SUMO already applied net_offset to every coordinate.
struct NetLocation {
  Vec2 net_offset;
  double conv_boundary[4] = {0, 0, 0, 0};  // xmin, ymin, xmax, ymax in the world frame
  std::string orig_boundary, proj_parameter;
  bool present = false;
};

struct RoadNet {
  std::string path;
  NetLocation location;
  std::vector<NetLane> lanes;
  std::vector<NetEdge> edges;
  std::vector<NetJunction> junctions;
  int connections = 0;

  int normal_edge_count() const;
  int internal_lane_count() const;
};

// Reads a .net.xml or .net.xml.gz (zlib reads both transparently). Throws
// coopsim::Error("<file>:<line>", ...) on malformed XML, bad numbers or shapes,
// references to unknown junctions/edges/lanes, and a net without lanes.
RoadNet read_net(const std::string& path);
// The same from text in memory (tests); `origin` names it in errors.
RoadNet parse_net(const std::string& xml_text, const std::string& origin);

}  // namespace coopsim::sim_bridge
