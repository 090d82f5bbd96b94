// The head of a .net.xml (see net_version.hpp): the prolog's comments and the root
// start tag, read from a gzip or plain stream until the tag closes (1 MiB at most).
#include "coopsim/sim_bridge/net_version.hpp"

#include <zlib.h>
#include <pugixml.hpp>

#include <filesystem>
#include <regex>
#include <system_error>

#include "coopsim/common/error.hpp"

#ifndef COOPSIM_SUMO_VERSION
#define COOPSIM_SUMO_VERSION ""  // set by sim_bridge/CMakeLists.txt from `sumo --version`
#endif

namespace fs = std::filesystem;

namespace coopsim::sim_bridge {

namespace {

constexpr size_t kMaxHeadBytes = 1 << 20;  // netconvert's header comment is a few KB

std::optional<SumoVersion> generator_in(const std::string& comment) {
  static const std::regex re(R"(SUMO\s+\S+\s+Version\s+(v?[0-9][0-9._]*))");
  std::smatch m;
  if (!std::regex_search(comment, m, re)) return std::nullopt;
  return parse_sumo_version(m[1].str());
}

// Reads the root element's attributes out of its start tag "<net a='b' ...>".
void read_root_tag(std::string tag, NetWriter& w) {
  if (tag.size() >= 2 && tag[tag.size() - 2] != '/') tag.insert(tag.size() - 1, "/");
  pugi::xml_document doc;
  if (!doc.load_string(tag.c_str())) return;
  const pugi::xml_node root = doc.document_element();
  if (std::string(root.name()) != "net") return;
  w.net_version = parse_sumo_version(root.attribute("version").value());
}

// True once the root start tag is complete in `head` (then `w` is filled).
bool scan_head(const std::string& head, NetWriter& w) {
  NetWriter found;
  for (size_t i = head.find('<'); i != std::string::npos; i = head.find('<', i)) {
    if (head.compare(i, 4, "<!--") == 0) {
      const size_t end = head.find("-->", i + 4);
      if (end == std::string::npos) return false;
      if (!found.generator) found.generator = generator_in(head.substr(i + 4, end - i - 4));
      i = end + 3;
    } else if (head.compare(i, 2, "<?") == 0 || head.compare(i, 2, "<!") == 0) {
      const size_t end = head.find('>', i);  // declaration, DOCTYPE
      if (end == std::string::npos) return false;
      i = end + 1;
    } else {
      char quote = 0;
      for (size_t j = i + 1; j < head.size(); ++j) {
        const char c = head[j];
        if (quote != 0) {
          if (c == quote) quote = 0;
        } else if (c == '"' || c == '\'') {
          quote = c;
        } else if (c == '>') {
          read_root_tag(head.substr(i, j - i + 1), found);
          w = found;
          return true;
        }
      }
      return false;
    }
  }
  return false;
}

std::string major_minor(const SumoVersion& v) {
  return std::to_string(v.major) + "." + std::to_string(v.minor);
}

}  // namespace

std::optional<SumoVersion> parse_sumo_version(const std::string& text) {
  static const std::regex re(R"(^\s*v?([0-9]+)[._]([0-9]+)(?:[._]([0-9]+))?)");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return std::nullopt;
  SumoVersion v;
  v.major = std::stoi(m[1].str());
  v.minor = std::stoi(m[2].str());
  if (m[3].matched) v.patch = std::stoi(m[3].str());
  return v;
}

std::string to_string(const SumoVersion& v) {
  return major_minor(v) + "." + std::to_string(v.patch);
}

std::optional<SumoVersion> installed_sumo_version() {
  return parse_sumo_version(COOPSIM_SUMO_VERSION);
}

NetWriter read_net_writer(const std::string& net_path) {
  NetWriter w;
  std::error_code ec;  // a name the OS refuses is "no such net", not an exception
  if (!fs::is_regular_file(net_path, ec)) return w;
  gzFile gz = gzopen(net_path.c_str(), "rb");
  if (gz == nullptr) return w;
  std::string head;
  char buf[1 << 14];
  int n = 0;
  while (head.size() < kMaxHeadBytes && (n = gzread(gz, buf, sizeof buf)) > 0) {
    head.append(buf, static_cast<size_t>(n));
    if (scan_head(head, w)) break;
  }
  gzclose(gz);
  return w;
}

void check_net_version(const std::string& net_path, const std::optional<SumoVersion>& installed) {
  if (!installed) return;
  const NetWriter w = read_net_writer(net_path);
  const bool newer_writer = w.generator && w.generator->newer_minor_than(*installed);
  const bool newer_format = w.net_version && w.net_version->newer_minor_than(*installed);
  if (!newer_writer && !newer_format) return;
  const SumoVersion& found = newer_writer ? *w.generator : *w.net_version;
  std::string by = newer_writer ? "SUMO " + to_string(found) : "SUMO " + major_minor(found) + "+";
  if (w.net_version) by += " (<net version=\"" + major_minor(*w.net_version) + "\">)";
  throw Error(net_path,
              "written by " + by + "; this machine has SUMO " + to_string(*installed) +
                  ": rebuild the network from its sources (OSM, plain XML) with netconvert " +
                  major_minor(*installed) + ", or install SUMO " + major_minor(found) +
                  " or newer");
}

void check_net_version(const std::string& net_path) {
  check_net_version(net_path, installed_sumo_version());
}

void check_sumocfg_net_version(const std::string& sumocfg_path) {
  pugi::xml_document doc;
  if (!doc.load_file(sumocfg_path.c_str())) return;
  const std::string net =
      doc.document_element().child("input").child("net-file").attribute("value").value();
  if (net.empty()) return;
  const fs::path p = fs::path(net).is_absolute()
                         ? fs::path(net)
                         : (fs::path(sumocfg_path).parent_path() / net).lexically_normal();
  check_net_version(p.string());
}

}  // namespace coopsim::sim_bridge
