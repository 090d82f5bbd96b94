#include "net_xml.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge::detail {

void XmlFile::load_file(const std::string& path, XmlFile& out) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path, "file not found");
  // gzopen reads gzip and plain files alike, so .net.xml.gz needs no special case.
  gzFile gz = gzopen(path.c_str(), "rb");
  if (gz == nullptr) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while ((n = gzread(gz, buf, sizeof buf)) > 0) text.append(buf, static_cast<size_t>(n));
  int err = 0;
  const char* msg = gzerror(gz, &err);
  const bool failed = n < 0 || (err != Z_OK && err != Z_STREAM_END);
  const std::string why = failed ? std::string(msg ? msg : "read error") : "";
  gzclose(gz);
  if (failed) throw Error(path, "cannot read (corrupt gzip?): " + why);
  out.origin_ = path;
  out.text_ = std::move(text);
  out.parse();
}

void XmlFile::load_text(const std::string& text, const std::string& origin, XmlFile& out) {
  out.origin_ = origin;
  out.text_ = text;
  out.parse();
}

void XmlFile::parse() {
  const pugi::xml_parse_result r = doc_.load_buffer(text_.data(), text_.size());
  if (!r) {
    throw Error(origin_ + ":" + std::to_string(line_of(r.offset)),
                std::string("malformed XML: ") + r.description());
  }
  if (!doc_.document_element()) throw Error(origin_, "empty XML document");
}

int XmlFile::line_of(std::ptrdiff_t offset) const {
  const auto end = text_.begin() + std::clamp<std::ptrdiff_t>(offset, 0, text_.size());
  return 1 + static_cast<int>(std::count(text_.begin(), end, '\n'));
}

std::string XmlFile::where(const pugi::xml_node& node) const {
  std::string s = origin_ + ":" + std::to_string(line_of(node.offset_debug())) + " <" + node.name();
  if (const auto id = node.attribute("id")) s += std::string(" id='") + id.value() + "'";
  return s + ">";
}

double parse_number(const std::string& text, const std::string& where) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    throw Error(where, "not a finite number: '" + text + "'");
  }
  return v;
}

double number_attr(const XmlFile& f, const pugi::xml_node& n, const char* name) {
  const auto a = n.attribute(name);
  if (!a) throw Error(f.where(n), std::string("missing attribute '") + name + "'");
  return parse_number(a.value(), f.where(n) + " attribute '" + name + "'");
}

double number_attr_or(const XmlFile& f, const pugi::xml_node& n, const char* name, double def) {
  return n.attribute(name) ? number_attr(f, n, name) : def;
}

std::vector<std::string> split_words(const std::string& text) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : text) {
    if (c == ' ' || c == ',' || c == '\t' || c == '\n' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::vector<Vec2> parse_shape(const std::string& text, const std::string& where) {
  std::vector<Vec2> pts;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size()) break;
    size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    const std::string tok = text.substr(i, j - i);
    const size_t c1 = tok.find(',');
    if (c1 == std::string::npos) throw Error(where, "shape point '" + tok + "' is not x,y");
    const size_t c2 = tok.find(',', c1 + 1);
    const std::string xs = tok.substr(0, c1);
    const std::string ys =
        tok.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1);
    pts.push_back({parse_number(xs, where + " shape"), parse_number(ys, where + " shape")});
    i = j;
  }
  return pts;
}

}  // namespace coopsim::sim_bridge::detail
