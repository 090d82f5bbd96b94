#pragma once
// Private helpers for reading SUMO XML files: gz-transparent loading, line numbers for
// errors (pugixml reports byte offsets) and strict number/shape parsing.
#include <pugixml.hpp>

#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge::detail {

class XmlFile {
 public:
  // Reads `path` (plain or gzip) and parses it; throws Error("<path>:<line>", ...).
  static void load_file(const std::string& path, XmlFile& out);
  static void load_text(const std::string& text, const std::string& origin, XmlFile& out);

  const pugi::xml_document& doc() const { return doc_; }
  const std::string& origin() const { return origin_; }
  int line_of(std::ptrdiff_t offset) const;
  // "<origin>:<line> <element id=...>" for error messages.
  std::string where(const pugi::xml_node& node) const;

 private:
  void parse();
  pugi::xml_document doc_;
  std::string origin_, text_;
};

// Strict parsing of an attribute; a missing or malformed value throws naming node.
double number_attr(const XmlFile& f, const pugi::xml_node& n, const char* name);
double number_attr_or(const XmlFile& f, const pugi::xml_node& n, const char* name, double def);
double parse_number(const std::string& text, const std::string& where);
// "x,y[,z] x,y[,z] ..." -> points (z dropped).
std::vector<Vec2> parse_shape(const std::string& text, const std::string& where);
std::vector<std::string> split_words(const std::string& text);  // spaces or commas

}  // namespace coopsim::sim_bridge::detail
