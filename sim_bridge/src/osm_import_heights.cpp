// Building heights for imported OSM buildings. polyconvert writes the footprints but
// not a usable height (its --all-attributes copies raw tag strings such as "12 m" or
// "3;4", which the static world would reject), so we read the tags ourselves and
// write one numeric `height` param per building, the way poly_reader.cpp reads it.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/poly_model.hpp"
#include "net_xml.hpp"
#include "osm_import_steps.hpp"

namespace coopsim::sim_bridge {

namespace {

std::string trimmed(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

// A plain non-negative decimal at s[i...]; advances i. No signs, exponents or hex.
std::optional<double> decimal_at(const std::string& s, size_t& i) {
  const size_t start = i;
  while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) ++i;
  if (i == start) return std::nullopt;
  const std::string text = s.substr(start, i - start);
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string format_m(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

std::optional<double> parse_osm_height_m(const std::string& value) {
  const std::string s = trimmed(value);
  size_t i = 0;
  const auto v = decimal_at(s, i);
  if (!v) return std::nullopt;
  std::optional<double> m;
  if (i < s.size() && s[i] == '\'') {  // feet and inches: 12' or 12'6"
    double inches = 0.0;
    ++i;
    if (i < s.size()) {
      const auto in = decimal_at(s, i);
      if (!in || i + 1 != s.size() || s[i] != '"') return std::nullopt;
      inches = *in;
      ++i;
    }
    m = *v * 0.3048 + inches * 0.0254;
  } else {
    while (i < s.size() && s[i] == ' ') ++i;
    const std::string unit = s.substr(i);
    if (unit.empty() || unit == "m") {
      m = *v;
    } else if (unit == "ft") {
      m = *v * 0.3048;
    }
  }
  if (!m || !(*m > 0.0)) return std::nullopt;
  return m;
}

std::optional<double> parse_osm_levels(const std::string& value) {
  const std::string s = trimmed(value);
  size_t i = 0;
  const auto v = decimal_at(s, i);
  if (!v || i != s.size() || !(*v > 0.0)) return std::nullopt;
  return v;
}

namespace detail {

void write_building_heights(const std::string& poly_path, const OsmScan& scan,
                            OsmImportReport& report) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r =
      doc.load_file(poly_path.c_str(), pugi::parse_default | pugi::parse_declaration);
  if (!r) throw Error(poly_path, std::string("malformed XML: ") + r.description());
  const double per_level_m = PolyConfig{}.metres_per_level;
  for (pugi::xml_node poly : doc.document_element().children("poly")) {
    if (std::string(poly.attribute("type").value()).rfind("building", 0) != 0) continue;
    ++report.buildings;
    // polyconvert names a polygon by its OSM id, pieces of a relation "<id>#<n>".
    std::string id = poly.attribute("id").value();
    id = id.substr(0, id.find('#'));
    const auto it = scan.building_tags.find(id);
    const OsmScan::BuildingTags tags =
        it == scan.building_tags.end() ? OsmScan::BuildingTags{} : it->second;
    std::optional<double> height_m;
    if (!tags.height.empty()) {
      height_m = parse_osm_height_m(tags.height);
      if (height_m) {
        ++report.heights_from_tag;
      } else {
        report.ignored_height_tags.push_back(id + ": height='" + tags.height + "'");
      }
    }
    if (!height_m && !tags.levels.empty()) {
      const auto levels = parse_osm_levels(tags.levels);
      if (levels) {
        height_m = *levels * per_level_m;
        ++report.heights_from_levels;
      } else {
        report.ignored_height_tags.push_back(id + ": building:levels='" + tags.levels + "'");
      }
    }
    if (!height_m) {
      ++report.heights_default;  // no param: poly_reader's type default applies
      continue;
    }
    pugi::xml_node p = poly.append_child("param");
    p.append_attribute("key") = "height";
    p.append_attribute("value") = format_m(*height_m).c_str();
  }
  if (!doc.save_file(poly_path.c_str(), "    ", pugi::format_default, pugi::encoding_utf8))
    throw Error(poly_path, "cannot write");
}

}  // namespace detail

}  // namespace coopsim::sim_bridge
