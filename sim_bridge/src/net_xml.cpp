#include "net_xml.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <new>

#include "coopsim/common/error.hpp"
#include "coopsim/common/file_size_cap.hpp"

namespace coopsim::sim_bridge::detail {

void XmlFile::load_file(const std::string& path, XmlFile& out) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path, "file not found");
  check_file_size(path, kMaxXmlBytes, "XML file");
  // gzopen reads gzip and plain files alike, so .net.xml.gz needs no special case.
  gzFile gz = gzopen(path.c_str(), "rb");
  if (gz == nullptr) throw Error(path, std::string("cannot open: ") + std::strerror(errno));
  // Read straight into the text, sized for a plain file (a gzip one grows by doubling,
  // to one byte past the cap, which tells an over-long one):
  // a city's 50 MB net appended 64 KB at a time was a tenth of its load time.
  std::string text;
  size_t len = 0;
  int n = 0;
  try {
    text.assign(static_cast<size_t>(std::filesystem::file_size(path)) + 1, '\0');
    for (;;) {
      if (len == text.size()) text.resize(std::min(2 * text.size(), kMaxXmlBytes + 1));
      const size_t want = std::min<size_t>(text.size() - len, 1u << 30);
      if (want == 0 || (n = gzread(gz, &text[len], static_cast<unsigned>(want))) <= 0) break;
      len += static_cast<size_t>(n);
    }
  } catch (const std::bad_alloc&) {
    gzclose(gz);
    throw Error(
        path, "out of memory while reading the XML file (" + std::to_string(len) + " bytes read)");
  }
  if (len > kMaxXmlBytes) {
    gzclose(gz);
    throw Error(path, "inflates to more than the limit of " + size_text(kMaxXmlBytes) +
                          " for an XML file (refused)");
  }
  text.resize(len);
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
  line_starts_.clear();
  const pugi::xml_parse_result r = doc_.load_buffer(text_.data(), text_.size());
  if (!r) {
    throw Error(origin_ + ":" + std::to_string(line_of(r.offset)),
                std::string("malformed XML: ") + r.description());
  }
  if (!doc_.document_element()) throw Error(origin_, "empty XML document");
}

int XmlFile::line_of(std::ptrdiff_t offset) const {
  if (line_starts_.empty()) {
    const char* const begin = text_.data();
    const char* const end = begin + text_.size();
    line_starts_.push_back(0);
    for (const void* nl = std::memchr(begin, '\n', text_.size()); nl != nullptr;) {
      const char* next = static_cast<const char*>(nl) + 1;
      line_starts_.push_back(static_cast<std::size_t>(next - begin));
      nl = std::memchr(next, '\n', static_cast<std::size_t>(end - next));
    }
  }
  const auto at = static_cast<std::size_t>(
      std::clamp<std::ptrdiff_t>(offset, 0, static_cast<std::ptrdiff_t>(text_.size())));
  // The line is the number of line starts at or before the offset.
  return static_cast<int>(std::upper_bound(line_starts_.begin(), line_starts_.end(), at) -
                          line_starts_.begin());
}

std::string XmlFile::where(const pugi::xml_node& node) const {
  std::string s = origin_ + ":" + std::to_string(line_of(node.offset_debug())) + " <" + node.name();
  if (const auto id = node.attribute("id")) s += std::string(" id='") + id.value() + "'";
  return s + ">";
}

Where Where::part(const char* what) const {
  Where w = *this;
  for (auto& p : w.parts_) {
    if (p == nullptr) {
      p = what;
      break;
    }
  }
  return w;
}

Where Where::attribute(const char* name) const {
  Where w = *this;
  w.attribute_ = name;
  return w;
}

std::string Where::str() const {
  std::string s = file_->where(node_);
  if (attribute_ != nullptr) s += std::string(" attribute '") + attribute_ + "'";
  for (const char* p : parts_) {
    if (p != nullptr) s += std::string(" ") + p;
  }
  return s;
}

namespace {

// The number spelled by [begin, end) exactly, else Error naming where.
double number_in(const char* begin, const char* end, const Where& where) {
  char* stop = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &stop);
  if (stop == begin || stop != end || errno == ERANGE || !std::isfinite(v)) {
    throw Error(where.str(), "not a finite number: '" + std::string(begin, end) + "'");
  }
  return v;
}

bool is_space(char c) {
  return std::isspace(static_cast<unsigned char>(c)) != 0;
}

}  // namespace

double parse_number(const char* text, const Where& where) {
  return number_in(text, text + std::strlen(text), where);
}

double number_attr(const XmlFile& f, const pugi::xml_node& n, const char* name) {
  const auto a = n.attribute(name);
  if (!a) throw Error(f.where(n), std::string("missing attribute '") + name + "'");
  return parse_number(a.value(), Where(f, n).attribute(name));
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

std::vector<Vec2> parse_shape(const char* text, const Where& where) {
  std::vector<Vec2> pts;
  const Where number_where = where.part("shape");
  const char* p = text;
  while (*p != '\0') {
    while (is_space(*p)) ++p;
    if (*p == '\0') break;
    const char* end = p;  // one "x,y[,z]" token
    while (*end != '\0' && !is_space(*end)) ++end;
    const char* c1 = std::find(p, end, ',');
    if (c1 == end) throw Error(where.str(), "shape point '" + std::string(p, end) + "' is not x,y");
    const char* c2 = std::find(c1 + 1, end, ',');
    pts.push_back({number_in(p, c1, number_where), number_in(c1 + 1, c2, number_where)});
    p = end;
  }
  return pts;
}

}  // namespace coopsim::sim_bridge::detail
