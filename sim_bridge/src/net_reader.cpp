// .net.xml -> RoadNet. SUMO nets are trusted for geometry but not for presence: a
// truncated or hand-edited file must fail with the file and line, not crash later.
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/net_model.hpp"
#include "net_xml.hpp"

namespace coopsim::sim_bridge {

using detail::Where;
using detail::XmlFile;

bool NetLane::allows(const std::string& vclass) const {
  auto has = [&](const std::vector<std::string>& v) {
    return std::find(v.begin(), v.end(), vclass) != v.end() ||
           std::find(v.begin(), v.end(), "all") != v.end();
  };
  if (!allow.empty()) return has(allow);
  return !has(disallow);
}

int RoadNet::normal_edge_count() const {
  return static_cast<int>(std::count_if(edges.begin(), edges.end(),
                                        [](const NetEdge& e) { return e.function.empty(); }));
}

int RoadNet::internal_lane_count() const {
  return static_cast<int>(
      std::count_if(lanes.begin(), lanes.end(), [](const NetLane& l) { return l.internal; }));
}

namespace {

constexpr int kMaxLaneIndex = 1 << 16;

void read_location(const XmlFile& f, const pugi::xml_node& n, NetLocation& loc) {
  loc.present = true;
  const Where w(f, n);
  const auto off = detail::parse_shape(n.attribute("netOffset").value(), w.part("netOffset"));
  if (off.size() == 1) loc.net_offset = off[0];
  const auto conv = detail::split_words(n.attribute("convBoundary").value());
  if (conv.size() == 4) {
    for (int i = 0; i < 4; ++i)
      loc.conv_boundary[i] = detail::parse_number(conv[i].c_str(), w.part("convBoundary"));
  } else if (!conv.empty()) {
    throw Error(w.str(), "convBoundary needs 4 numbers");
  }
  loc.orig_boundary = n.attribute("origBoundary").value();
  loc.proj_parameter = n.attribute("projParameter").value();
}

void read_edge(const XmlFile& f, const pugi::xml_node& n, RoadNet& net) {
  NetEdge e;
  e.id = n.attribute("id").value();
  if (e.id.empty()) throw Error(f.where(n), "edge without id");
  e.function = n.attribute("function").value();
  if (e.function == "normal") e.function.clear();
  e.from = n.attribute("from").value();
  e.to = n.attribute("to").value();
  for (const pugi::xml_node& ln : n.children("lane")) {
    NetLane l;
    const Where w(f, ln);
    l.id = ln.attribute("id").value();
    if (l.id.empty()) throw Error(w.str(), "lane without id");
    l.edge_id = e.id;
    // A whole number that fits an int before the cast: 3e105 made the cast undefined
    // (found by the net_xml fuzzer). SUMO numbers lanes 0.. per edge.
    const double index = detail::number_attr(f, ln, "index");
    if (!(index >= 0.0 && index <= kMaxLaneIndex) || index != std::floor(index))
      throw Error(w.attribute("index").str(), "lane index must be a whole number in [0, " +
                                                  std::to_string(kMaxLaneIndex) + "], got " +
                                                  ln.attribute("index").value());
    l.index = static_cast<int>(index);
    l.width_m = detail::number_attr_or(f, ln, "width", 3.2);
    if (l.width_m <= 0.0) throw Error(w.str(), "lane width must be > 0");
    l.speed_mps = detail::number_attr_or(f, ln, "speed", l.speed_mps);
    l.internal = e.function == "internal";
    l.allow = detail::split_words(ln.attribute("allow").value());
    l.disallow = detail::split_words(ln.attribute("disallow").value());
    if (!ln.attribute("shape")) throw Error(w.str(), "lane without shape");
    l.shape = detail::parse_shape(ln.attribute("shape").value(), w);
    if (l.shape.size() < 2) throw Error(w.str(), "lane shape needs at least 2 points");
    e.lanes.push_back(static_cast<int>(net.lanes.size()));
    net.lanes.push_back(std::move(l));
  }
  std::sort(e.lanes.begin(), e.lanes.end(),
            [&](int a, int b) { return net.lanes[a].index < net.lanes[b].index; });
  net.edges.push_back(std::move(e));
}

void read_junction(const XmlFile& f, const pugi::xml_node& n, RoadNet& net) {
  NetJunction j;
  j.id = n.attribute("id").value();
  if (j.id.empty()) throw Error(f.where(n), "junction without id");
  j.type = n.attribute("type").value();
  j.pos = {detail::number_attr(f, n, "x"), detail::number_attr(f, n, "y")};
  if (n.attribute("shape"))
    j.shape = detail::parse_shape(n.attribute("shape").value(), Where(f, n));
  net.junctions.push_back(std::move(j));
}

// Every id an element names must exist: a net edited by hand (or truncated) is
// caught here rather than as a lane that silently vanishes from the road mask.
void check_references(const XmlFile& f, const pugi::xml_node& root, const RoadNet& net) {
  std::unordered_set<std::string> junctions, edges, lanes;
  for (const auto& j : net.junctions) junctions.insert(j.id);
  for (const auto& e : net.edges) edges.insert(e.id);
  for (const auto& l : net.lanes) lanes.insert(l.id);
  for (const pugi::xml_node& n : root.children("edge")) {
    for (const char* a : {"from", "to"}) {
      const std::string v = n.attribute(a).value();
      if (!v.empty() && !junctions.count(v)) {
        throw Error(f.where(n), std::string(a) + " names unknown junction '" + v + "'");
      }
    }
  }
  for (const pugi::xml_node& n : root.children("junction")) {
    for (const char* a : {"incLanes", "intLanes"}) {
      for (const auto& v : detail::split_words(n.attribute(a).value())) {
        if (!lanes.count(v))
          throw Error(f.where(n), std::string(a) + " names unknown lane '" + v + "'");
      }
    }
  }
  for (const pugi::xml_node& n : root.children("connection")) {
    for (const char* a : {"from", "to"}) {
      const std::string v = n.attribute(a).value();
      if (!edges.count(v))
        throw Error(f.where(n), std::string(a) + " names unknown edge '" + v + "'");
    }
    const std::string via = n.attribute("via").value();
    if (!via.empty() && !lanes.count(via))
      throw Error(f.where(n), "via names unknown lane '" + via + "'");
  }
}

RoadNet parse_doc(const XmlFile& f) {
  const pugi::xml_node root = f.doc().document_element();
  if (std::string(root.name()) != "net") {
    throw Error(f.where(root), "expected a SUMO network with root <net>");
  }
  RoadNet net;
  net.path = f.origin();
  for (const pugi::xml_node& n : root.children()) {
    const std::string tag = n.name();
    if (tag == "location") {
      read_location(f, n, net.location);
    } else if (tag == "edge") {
      read_edge(f, n, net);
    } else if (tag == "junction") {
      read_junction(f, n, net);
    } else if (tag == "connection") {
      ++net.connections;
    }
  }
  if (net.lanes.empty()) throw Error(f.origin(), "network has no lanes");
  check_references(f, root, net);
  return net;
}

}  // namespace

RoadNet read_net(const std::string& path) {
  XmlFile f;
  XmlFile::load_file(path, f);
  return parse_doc(f);
}

RoadNet parse_net(const std::string& xml_text, const std::string& origin) {
  XmlFile f;
  XmlFile::load_text(xml_text, origin, f);
  return parse_doc(f);
}

}  // namespace coopsim::sim_bridge
