#pragma once
// What built this binary and what it runs on: recorded with every stored run and
// benchmark night, so a number can be traced to a commit and compared only with numbers
// from the same kind of machine.
#include <cstdint>
#include <string>

namespace coopsim {

// The source tree's commit at build time (40 hex digits), "+dirty" appended when
// tracked files had uncommitted changes; "unknown" when built outside a git checkout.
std::string build_commit();
// The commit alone (no "+dirty"), or "unknown".
std::string build_commit_hash();
bool build_tree_dirty();

struct MachineInfo {
  std::string cpu_model;           // /proc/cpuinfo "model name"
  int cores = 0;                   // CPUs this process may run on (affinity mask)
  std::uint64_t memory_bytes = 0;  // MemTotal
  std::string hostname;
};
MachineInfo machine_info();

// A short stable id of the machine's kind, for "compare timings only on the same
// machine": FNV-1a of the CPU model, the core count and the memory rounded to whole GiB
// (16 hex digits). The hostname is not part of it: two identical CI runners share it.
std::string machine_fingerprint(const MachineInfo& m);
std::string machine_fingerprint();

}  // namespace coopsim
