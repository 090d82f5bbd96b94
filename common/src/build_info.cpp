#include "coopsim/common/build_info.hpp"

#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/stable_hash.hpp"
#include "coopsim_git_commit.hpp"  // generated at build time by cmake/git_commit.cmake

namespace coopsim {

std::string build_commit_hash() {
  return COOPSIM_GIT_COMMIT;
}
bool build_tree_dirty() {
  return COOPSIM_GIT_DIRTY != 0;
}
std::string build_commit() {
  return build_commit_hash() + (build_tree_dirty() ? "+dirty" : "");
}

namespace {
std::uint64_t mem_total_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemTotal:") return kib * 1024;
  }
  return 0;
}

int cores_available() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return CPU_COUNT(&set);
  const long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 0;
}
}  // namespace

MachineInfo machine_info() {
  MachineInfo m;
  m.cpu_model = cpu_model_name();
  m.cores = cores_available();
  m.memory_bytes = mem_total_bytes();
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) == 0) m.hostname = host;
  return m;
}

std::string machine_fingerprint(const MachineInfo& m) {
  const std::uint64_t gib = (m.memory_bytes + (std::uint64_t(1) << 29)) >> 30;
  std::ostringstream key;
  key << m.cpu_model << '|' << m.cores << '|' << gib;
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(fnv1a(key.str())));
  return hex;
}

std::string machine_fingerprint() {
  return machine_fingerprint(machine_info());
}

}  // namespace coopsim
