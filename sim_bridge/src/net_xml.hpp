#pragma once
// Private helpers for reading SUMO XML files: gz-transparent loading, line numbers for
// errors (pugixml reports byte offsets) and strict number/shape parsing.
//
// Cost: loading is linear in the file. Locations for messages are Where values (a
// pointer and a node handle), spelled out only when an error or warning is raised;
// the first line number asked for indexes the line starts once, later ones are a
// binary search. An eager "file:line" per element made a city-sized net quadratic.
#include <pugixml.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge::detail {

// The cap on a SUMO XML file (.net.xml, .poly.xml, .sumocfg) read whole, plain or after
// gunzip: a 15 km x 15 km city's net is 50 MB, and pugixml's DOM needs about as much
// again. A gzip file is capped on what it inflates to, so a small bomb is refused too.
inline constexpr std::size_t kMaxXmlBytes = std::size_t(512) << 20;

class XmlFile {
 public:
  // Reads `path` (plain or gzip) and parses it; throws Error("<path>:<line>", ...), and
  // Error(path, ...) naming kMaxXmlBytes for a file over it (before reading a plain
  // one, as soon as a gzip one inflates past it).
  static void load_file(const std::string& path, XmlFile& out);
  static void load_text(const std::string& text, const std::string& origin, XmlFile& out);

  const pugi::xml_document& doc() const { return doc_; }
  const std::string& origin() const { return origin_; }
  // 1-based line of a byte offset (clamped to the text). Not thread-safe on the first
  // call, which builds the line index.
  int line_of(std::ptrdiff_t offset) const;
  // "<origin>:<line> <element id=...>" for error messages.
  std::string where(const pugi::xml_node& node) const;

 private:
  void parse();
  pugi::xml_document doc_;
  std::string origin_, text_;
  mutable std::vector<std::size_t> line_starts_;  // offsets of each line's first byte
};

// An element named in a message, and optionally which part of it ("netOffset",
// "attribute 'width'"): str() gives "<origin>:<line> <element id=...>" followed by the
// parts, each after a space. Cheap to make and copy; only str() reads line numbers.
class Where {
 public:
  Where(const XmlFile& file, const pugi::xml_node& node) : file_(&file), node_(node) {}
  // This place with one more part (pointers to strings that outlive the Where; at
  // most kMaxParts, a part beyond them is dropped).
  Where part(const char* what) const;
  // attribute 'name' (name must outlive the Where).
  Where attribute(const char* name) const;
  std::string str() const;

 private:
  static constexpr int kMaxParts = 4;
  const XmlFile* file_;
  pugi::xml_node node_;
  std::array<const char*, kMaxParts> parts_{};
  const char* attribute_ = nullptr;
};

// Strict parsing of an attribute; a missing or malformed value throws naming node.
double number_attr(const XmlFile& f, const pugi::xml_node& n, const char* name);
double number_attr_or(const XmlFile& f, const pugi::xml_node& n, const char* name, double def);
double parse_number(const std::string& text, const std::string& where);
double parse_number(const char* text, const Where& where);
// "x,y[,z] x,y[,z] ..." -> points (z dropped); an error names where.part("shape").
std::vector<Vec2> parse_shape(const char* text, const Where& where);
std::vector<std::string> split_words(const std::string& text);  // spaces or commas

}  // namespace coopsim::sim_bridge::detail
