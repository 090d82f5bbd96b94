#pragma once
// DDS latency of a reader's samples as they arrive: a data-available listener notes,
// for each new sample, the time since its writer's source timestamp (both Cyclone's
// dds_time(), the host's real-time clock: meaningful between processes and network
// namespaces of one host, not between hosts whose clocks differ). The samples are
// looked at serialized (dds_readcdr, no deserialization) and marked read; the owner
// takes them as before (a take ignores the read mark). Runs on Cyclone's delivering
// thread (the writer's own for a reader in the writer's process), so it is thread-safe.
#include <cstdint>
#include <mutex>
#include <vector>

namespace coopsim::comm {

class ArrivalLatency {
 public:
  // `reader`: a Reader's handle(); samples of `own_writer` (a Writer's handle(), or 0) are
  // not noted: a reader that hears its own writer would count a local delivery.
  ArrivalLatency(int32_t reader, int32_t own_writer);
  ~ArrivalLatency();  // detaches the listener (waits for a call in progress)
  ArrivalLatency(const ArrivalLatency&) = delete;
  ArrivalLatency& operator=(const ArrivalLatency&) = delete;

  // The latencies (ms) noted since the last call.
  std::vector<double> take_ms();

  void on_data(int32_t reader);  // the listener's body (public for the C callback)

 private:
  int32_t reader_;
  uint64_t own_writer_ = 0;  // its instance handle
  std::mutex mutex_;
  std::vector<double> ms_;
};

}  // namespace coopsim::comm
