#include "coopsim/comm/dds_security.hpp"

#include <dds/dds.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <set>

#include "coopsim/common/error.hpp"
#include "security_log.hpp"

namespace coopsim::comm {

namespace fs = std::filesystem;

namespace {

constexpr size_t kMaxSecurityNameChars = 64;
// Past this many distinct rejection texts only the count grows, so a peer retrying a
// handshake every second cannot flood the log.
constexpr size_t kMaxLoggedRejections = 64;

std::atomic<uint64_t> g_rejections{0};
std::mutex g_log_mutex;
std::set<std::string> g_logged;
std::string g_recent_errors;  // errors since the last take_security_errors()
bool g_capturing = false;     // a secured create is running: its errors go to the caller

// Cyclone's warnings and errors about remote peers that security refused. Its texts
// (ddsi_security_omg.c, ddsi_handshake.c): "Plugin does not allow remote participant",
// "Non secure remote writer ... is not allowed", "... security_attributes mismatch",
// handshake and credential failures.
bool is_rejection(const std::string& m) {
  for (const char* word :
       {"not allowed", "Not allowed", "security_attributes mismatch", "authenticat", "handshake",
        "Handshake", "validate_remote", "does not allow", "downgrade participant"})
    if (m.find(word) != std::string::npos) return true;
  return false;
}

void log_sink(void*, const dds_log_data_t* d) {
  std::string m(d->message, d->size);
  while (!m.empty() && (m.back() == '\n' || m.back() == ' ')) m.pop_back();
  const std::lock_guard<std::mutex> lock(g_log_mutex);
  if ((d->priority & DDS_LC_ERROR) != 0 && g_capturing) {
    // The caller's Error carries these in one line; printed too they would make three.
    g_recent_errors += (g_recent_errors.empty() ? "" : "; ") + m;
    if (g_recent_errors.size() > 4096) g_recent_errors.erase(0, g_recent_errors.size() - 4096);
    return;
  }
  // Remote refusals are Cyclone warnings; refusals of our own entities are errors and
  // reach the caller as a failed create (Participant, Writer).
  if ((d->priority & DDS_LC_WARNING) != 0 && is_rejection(m)) {
    g_rejections.fetch_add(1);
    // GUIDs differ per peer; the text before them says what was refused.
    const std::string key = m.substr(0, m.find_first_of("0123456789"));
    if (g_logged.size() < kMaxLoggedRejections && g_logged.insert(key).second)
      spdlog::warn("dds security refused a remote peer: {} (further ones only counted)", m);
    return;
  }
  // Everything else as Cyclone's default sink prints it.
  std::fprintf(stderr, "%s\n", m.c_str());
}

}  // namespace

namespace detail {

void install_security_log_sink() {
  static std::once_flag once;
  std::call_once(once, [] { dds_set_log_sink(&log_sink, nullptr); });
}

void capture_security_errors(bool on) {
  const std::lock_guard<std::mutex> lock(g_log_mutex);
  g_capturing = on;
  if (on) g_recent_errors.clear();
}

std::string take_security_errors() {
  const std::lock_guard<std::mutex> lock(g_log_mutex);
  std::string e;
  e.swap(g_recent_errors);
  g_capturing = false;
  return e;
}

}  // namespace detail

uint64_t security_rejections() {
  return g_rejections.load();
}

std::string security_name_problem(const std::string& name) {
  if (name.empty()) return "empty name";
  if (name.size() > kMaxSecurityNameChars)
    return "longer than " + std::to_string(kMaxSecurityNameChars) + " characters";
  if (name[0] == '.') return "starts with '.'";
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.')
      return std::string("character '") + c + "' (allowed: letters, digits, _ - .)";
  return "";
}

std::string security_plugin_dir() {
  if (const char* dir = std::getenv("COOPSIM_DDS_SECURITY_LIBDIR"); dir && *dir) return dir;
  return "/usr/lib/x86_64-linux-gnu/libddsc0debian";
}

SecurityFiles security_files(const DdsSecurityConfig& c, const std::string& where) {
  const fs::path dir(c.dir);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw Error(where + " " + c.dir,
                "not a folder (make one with: coopsim pki init " + c.dir + " --cavs ...)");
  if (const std::string why = security_name_problem(c.identity); !why.empty())
    throw Error(where + " " + c.dir, "identity '" + c.identity + "': " + why);
  if (!fs::is_directory(dir / c.identity, ec))
    throw Error(where + " " + (dir / c.identity).string(),
                "no identity '" + c.identity + "' in this folder (coopsim pki init ... --cavs " +
                    "names the CAV identities; bridge, server and run are always made)");
  SecurityFiles f;
  f.ca = (dir / "ca.pem").string();
  f.governance = (dir / "governance.p7s").string();
  f.certificate = (dir / c.identity / "cert.pem").string();
  f.private_key = (dir / c.identity / "key.pem").string();
  f.permissions = (dir / c.identity / "permissions.p7s").string();
  for (const std::string* p :
       {&f.ca, &f.governance, &f.certificate, &f.private_key, &f.permissions})
    if (!fs::is_regular_file(*p, ec)) throw Error(where + " " + *p, "missing file");
  const std::string plugins = security_plugin_dir();
  for (const char* lib : {"auth", "ac", "crypto"}) {
    const std::string so = plugins + "/libdds_security_" + lib + ".so";
    if (!fs::is_regular_file(so, ec))
      throw Error(where + " " + so,
                  "Cyclone's security plugin is missing (Debian: libddsc0debian; other "
                  "installs: set COOPSIM_DDS_SECURITY_LIBDIR)");
  }
  return f;
}

}  // namespace coopsim::comm
