#pragma once
// SIGINT/SIGTERM for a long command, in one place: while a StopSignals lives, either
// signal sets a lock-free flag that the job polls between steps (it then finishes the
// step, writes its summary and returns), and the previous handlers come back when it
// goes. One instance at a time (the flag is process-wide, as signals are).
#include <atomic>
#include <csignal>

namespace coopsim::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The flag the jobs take (`const std::atomic<bool>* stop`).
  const std::atomic<bool>* flag() const;
  bool stopped() const { return flag()->load(); }
  int signal_number() const;  // the last signal received, 0 when none

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace coopsim::cli
