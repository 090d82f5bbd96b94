#pragma once
// Who writes a run: enough to tell later, from another process, that the writer is gone
// (SIGKILL, OOM, power cut) so its run is not shown as `running` forever.
//
// host is "<hostname>/<boot id>": a reboot changes the boot id, so every writer of the
// previous boot is gone. start is the process start time in clock ticks since boot
// (/proc/<pid>/stat field 22): with the pid it names one process, not a reused pid.
#include <cstdint>
#include <string>

namespace coopsim::server {

struct WriterIdentity {
  std::int64_t pid = 0;
  std::string host;
  std::string start;
};

WriterIdentity this_process_writer();

// True only when the writer surely is gone: same host, and no process with that pid and
// start time (or another boot). False for another host (it cannot be checked from here)
// and for identities without a pid (runs stored before writers were recorded).
bool writer_is_gone(const WriterIdentity& writer);

}  // namespace coopsim::server
