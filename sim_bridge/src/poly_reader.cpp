// SUMO polygon files -> buildings. Heights: the `height` param (metres), else
// `building:levels` x metres_per_level (what polyconvert keeps from OSM), else a
// default by type. Broken outlines are skipped and counted, not fatal: OSM exports
// routinely contain a few.
#include <algorithm>
#include <cmath>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/poly_model.hpp"
#include "net_xml.hpp"

namespace coopsim::sim_bridge {

using detail::Where;
using detail::XmlFile;

namespace {

// Limits on what one building may be; beyond them the input is wrong, not a building.
// The tallest building on Earth is 828 m; OSM's most detailed footprints have a few
// thousand points (and the self-intersection test is superlinear in them).
constexpr double kMaxBuildingHeightM = 1000.0;
constexpr size_t kMaxOutlinePoints = 20000;

double checked_height(const Where& w, double v, const std::string& param, const std::string& text) {
  if (!(v > 0.0)) throw Error(w.str(), "param " + param + " must be > 0, got " + text);
  if (!(v <= kMaxBuildingHeightM))
    throw Error(w.str(), "param " + param + " gives a height over 1000 m, got " + text);
  return v;
}

std::string param_of(const pugi::xml_node& poly, const char* key) {
  for (const pugi::xml_node& p : poly.children("param")) {
    if (std::string(p.attribute("key").value()) == key) return p.attribute("value").value();
  }
  return "";
}

bool is_house_type(const std::string& type) {
  for (const char* t :
       {"building.house", "building.detached", "building.garage", "building.garages",
        "building.shed", "building.bungalow", "building.semidetached_house"}) {
    if (type == t) return true;
  }
  return false;
}

double height_of(const Where& w, const pugi::xml_node& poly, const std::string& type,
                 const PolyConfig& cfg) {
  const std::string h = param_of(poly, "height");
  if (!h.empty()) {
    // OSM heights may carry a unit suffix ("12 m"); metres are the only one we accept.
    std::string num = h;
    if (num.size() > 1 && num.back() == 'm') num.pop_back();
    while (!num.empty() && num.back() == ' ') num.pop_back();
    return checked_height(w, detail::parse_number(num.c_str(), w.part("param height")), "height",
                          h);
  }
  const std::string lv = param_of(poly, "building:levels");
  if (!lv.empty()) {
    const double v = detail::parse_number(lv.c_str(), w.part("param building:levels"));
    if (!(v > 0.0)) throw Error(w.str(), "param building:levels must be > 0, got " + lv);
    return checked_height(w, v * cfg.metres_per_level, "building:levels", lv);
  }
  return is_house_type(type) ? cfg.default_house_height_m : cfg.default_height_m;
}

// Drops the closing duplicate and consecutive duplicates, orients counter-clockwise.
std::vector<Vec2> clean_outline(std::vector<Vec2> pts) {
  std::vector<Vec2> out;
  for (const Vec2& p : pts) {
    if (out.empty() || std::hypot(p.x - out.back().x, p.y - out.back().y) > 1e-6) out.push_back(p);
  }
  while (out.size() > 1 &&
         std::hypot(out.front().x - out.back().x, out.front().y - out.back().y) <= 1e-6) {
    out.pop_back();
  }
  if (out.size() >= 3 && polygon_area(out) < 0.0) std::reverse(out.begin(), out.end());
  return out;
}

PolyData parse_doc(const XmlFile& f, const PolyConfig& cfg) {
  PolyData out;
  for (const pugi::xpath_node& xn : f.doc().select_nodes("//poly")) {
    const pugi::xml_node n = xn.node();
    const std::string type = n.attribute("type").value();
    if (type.rfind("building", 0) != 0) {
      ++out.ignored_polygons;
      continue;
    }
    const Where w(f, n);
    const std::string id = n.attribute("id").value();
    auto skip = [&](const std::string& why) {
      out.warnings.push_back(w.str() + ": " + why);
      out.skipped_buildings.push_back(id.empty() ? w.str() : id);
    };
    const std::string geo = n.attribute("geo").value();
    if (geo == "1" || geo == "true") {
      skip("geo (lon/lat) shape skipped; convert it with polyconvert --net-file");
      continue;
    }
    if (!n.attribute("shape")) throw Error(w.str(), "poly without shape");
    Building b;
    b.id = id;
    b.type = type;
    b.outline = clean_outline(detail::parse_shape(n.attribute("shape").value(), w));
    if (b.outline.size() < 3) {
      skip("building outline has fewer than 3 distinct points, skipped");
      continue;
    }
    if (b.outline.size() > kMaxOutlinePoints) {
      skip("building outline has " + std::to_string(b.outline.size()) +
           " points, over the limit of " + std::to_string(kMaxOutlinePoints) + ", skipped");
      continue;
    }
    if (polygon_self_intersects(b.outline)) {
      skip("building outline intersects itself, skipped");
      continue;
    }
    if (std::fabs(polygon_area(b.outline)) < 1e-6) {
      skip("building outline has zero area, skipped");
      continue;
    }
    b.height_m = height_of(w, n, type, cfg);
    out.buildings.push_back(std::move(b));
  }
  return out;
}

}  // namespace

PolyData read_polygons(const std::string& path, const PolyConfig& config) {
  XmlFile f;
  XmlFile::load_file(path, f);
  return parse_doc(f, config);
}

PolyData parse_polygons(const std::string& xml_text, const std::string& origin,
                        const PolyConfig& config) {
  XmlFile f;
  XmlFile::load_text(xml_text, origin, f);
  return parse_doc(f, config);
}

}  // namespace coopsim::sim_bridge
