#pragma once
// SIGINT/SIGTERM for a long command, in one place: while a StopSignals lives, either
// signal sets a lock-free flag that the job polls between steps (it then finishes the
// step, writes its summary and returns), and the previous handlers come back when it
// goes. One instance at a time (the flag is process-wide, as signals are).
// A command that stopped on a signal still writes its summary, then exits 128 + signal
// (130 SIGINT, 143 SIGTERM), as a shell reports an interrupted command, so a script
// never takes a cut-short run for a whole one: it throws coopsim::Interrupted (the one
// interruption error, common/interrupted.hpp), which run_cli turns into that exit code.
#include <atomic>
#include <csignal>

namespace coopsim::cli {

// The last SIGINT/SIGTERM a StopSignals caught, 0 when none: for a stop that ended a
// wait before the job had anything to summarise (an Interrupted thrown while connecting).
int last_stop_signal();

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
  // Throws coopsim::Interrupted (no message) when the job says it stopped early and a
  // signal made it.
  void throw_if_interrupted(bool job_interrupted) const;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace coopsim::cli
