// The OSM pre-check of `scenario import-osm`: one pass over the XML before any tool
// runs, so a wrong file fails in a second with a one-line cause, not after netconvert.
// It also collects the building tags the height step needs (polyconvert keeps them
// only as raw strings, and only with --all-attributes).
#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/osm_import.hpp"
#include "net_xml.hpp"

namespace coopsim::sim_bridge {

namespace {

// highway=* values SUMO's osmNetconvert type map opens to passenger cars (service
// roads are delivery-only there, tracks and paths are not imported).
bool is_drivable_highway(const std::string& v) {
  for (const char* t : {"motorway", "trunk", "primary", "secondary", "tertiary", "unclassified",
                        "residential", "living_street", "motorway_link", "trunk_link",
                        "primary_link", "secondary_link", "tertiary_link"}) {
    if (v == t) return true;
  }
  return false;
}

struct Tags {
  std::string highway, building, height, levels, type, area;
};

Tags tags_of(const pugi::xml_node& n) {
  Tags t;
  for (const pugi::xml_node& tag : n.children("tag")) {
    const std::string k = tag.attribute("k").value();
    const char* v = tag.attribute("v").value();
    if (k == "highway") {
      t.highway = v;
    } else if (k == "building") {
      t.building = v;
    } else if (k == "height") {
      t.height = v;
    } else if (k == "building:levels") {
      t.levels = v;
    } else if (k == "type") {
      t.type = v;
    } else if (k == "area") {
      t.area = v;
    }
  }
  return t;
}

// The first bytes say whether this can be XML at all (a .pbf extract is binary), so
// a wrong file does not get a parser message about some line deep inside it.
void check_looks_like_xml(const std::string& path) {
  if (path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0) return;  // zlib reads it
  std::ifstream in(path, std::ios::binary);
  char head[64] = {};
  in.read(head, sizeof head);
  const std::streamsize n = in.gcount();
  std::streamsize i = 0;
  if (n >= 3 && static_cast<unsigned char>(head[0]) == 0xEF) i = 3;  // UTF-8 BOM
  while (i < n && (head[i] == ' ' || head[i] == '\n' || head[i] == '\r' || head[i] == '\t')) ++i;
  if (i >= n || head[i] != '<') {
    throw Error(path,
                "not OSM XML (does not start with '<'; a .pbf extract needs converting "
                "first, e.g. osmium cat FILE.osm.pbf -o FILE.osm)");
  }
}

}  // namespace

OsmScan scan_osm(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(path, "OSM file not found");
  check_looks_like_xml(path);
  detail::XmlFile f;
  try {
    detail::XmlFile::load_file(path, f);
  } catch (const Error& e) {
    throw Error(path, std::string("not OSM XML: ") + e.what());
  }
  const pugi::xml_node root = f.doc().document_element();
  if (std::string(root.name()) != "osm") {
    throw Error(path,
                std::string("not OSM XML (root element <") + root.name() + ">, expected <osm>)");
  }
  OsmScan s;
  for (const pugi::xml_node& n : root.children()) {
    const std::string kind = n.name();
    if (kind == "node") {
      ++s.nodes;
      continue;
    }
    if (kind != "way" && kind != "relation") continue;
    const Tags t = tags_of(n);
    const bool way = kind == "way";
    way ? ++s.ways : ++s.relations;
    if (way && is_drivable_highway(t.highway) && t.area != "yes") ++s.drivable_ways;
    if (!t.building.empty() && t.building != "no" && (way || t.type == "multipolygon")) {
      ++s.buildings;
      // A way and a relation may share a number (separate OSM id spaces); polyconvert
      // names both by it, and ways are by far the common case, so ways win.
      const std::string id = n.attribute("id").value();
      if (way || !s.building_tags.count(id)) s.building_tags[id] = {t.height, t.levels};
    }
  }
  if (s.drivable_ways == 0) {
    throw Error(path,
                "no drivable roads (no way tagged highway=motorway/trunk/primary/"
                "secondary/tertiary/unclassified/residential/living_street)");
  }
  return s;
}

}  // namespace coopsim::sim_bridge
