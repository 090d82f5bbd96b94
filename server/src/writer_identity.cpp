#include "writer_identity.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace coopsim::server {

namespace {

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string host_id() {
  char name[256] = {0};
  if (gethostname(name, sizeof name - 1) != 0) name[0] = '\0';
  return std::string(name) + "/" + first_line("/proc/sys/kernel/random/boot_id");
}

// Field 22 of /proc/<pid>/stat; "" when the process does not exist or is a zombie (dead,
// not yet reaped). The command name (field 2) is in parentheses and may hold spaces:
// count fields after its last ')'.
std::string start_ticks(std::int64_t pid) {
  const std::string stat = first_line("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return "";
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int k = 3; k <= 22 && (fields >> field); ++k) {
    if (k == 3 && (field == "Z" || field == "X")) return "";
    if (k == 22) return field;
  }
  return "";
}

}  // namespace

WriterIdentity this_process_writer() {
  WriterIdentity w;
  w.pid = static_cast<std::int64_t>(getpid());
  w.host = host_id();
  w.start = start_ticks(w.pid);
  return w;
}

bool writer_is_gone(const WriterIdentity& writer) {
  if (writer.pid <= 0 || writer.host.empty()) return false;
  static const std::string here = host_id();
  const auto slash = writer.host.rfind('/');
  if (writer.host.substr(0, slash) != here.substr(0, here.rfind('/'))) return false;
  if (writer.host != here) return true;  // this host, another boot
  const std::string start = start_ticks(writer.pid);
  return start.empty() || start != writer.start;
}

}  // namespace coopsim::server
