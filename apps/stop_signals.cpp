#include "stop_signals.hpp"

#include "coopsim/common/interrupted.hpp"

namespace coopsim::cli {

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;
static_assert(std::atomic<bool>::is_always_lock_free, "the flag is set in a signal handler");

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_stop.store(true);
}

}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
}

const std::atomic<bool>* StopSignals::flag() const {
  return &g_stop;
}

int last_stop_signal() {
  return g_signal;
}

int StopSignals::signal_number() const {
  return g_signal;
}

void StopSignals::throw_if_interrupted(bool job_interrupted) const {
  if (job_interrupted && g_signal != 0) throw Interrupted("", "", g_signal);
}

}  // namespace coopsim::cli
