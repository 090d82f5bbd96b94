#pragma once
// A headless `sumo` child process with a TraCI port, owned RAII-style: the
// destructor kills (SIGTERM, then SIGKILL after a grace period) and reaps it, and the
// child carries PR_SET_PDEATHSIG(SIGKILL), so SUMO dies with us even when we are
// SIGKILLed. The child runs in its own process group (a terminal's Ctrl-C reaches
// only coopsim, which then stops cleanly) with stdout and stderr in `log_path`.
//
// Note: PDEATHSIG fires when the thread that forked exits; start SUMO from a thread
// that lives as long as the run (the main thread in the CLI).
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace coopsim::sim_bridge {

struct SumoLaunchOptions {
  std::string sumo_binary;  // a path or a name on PATH; see default_sumo_binary()
  std::string sumocfg_path;
  int port = 0;  // 0: pick a free one
  std::uint64_t seed = 42;
  double step_length_s = 0.1;
  int num_clients = 1;   // SUMO's --num-clients (multi-client runs use setOrder)
  std::string log_path;  // SUMO's stdout + stderr
  std::vector<std::string> extra_args;
};

// The simulation options every transport gives SUMO after `-c <config>`: seed, step
// length, collisions detected (and only warned about, so the run can score them) and
// no per-step console output.
std::vector<std::string> sumo_simulation_args(std::uint64_t seed, double step_length_s);

// $COOPSIM_SUMO when set, else "sumo" (looked up on PATH).
std::string default_sumo_binary();

// The full path of `binary` (searching PATH for a bare name); throws coopsim::Error
// naming the binary when it is missing or not executable.
std::string resolve_executable(const std::string& binary);

// A TCP port on 127.0.0.1 that was free a moment ago (bind to port 0, ask, close).
int pick_free_port();

class SumoProcess {
 public:
  // Checks the binary and the config, then forks and execs SUMO. Throws
  // coopsim::Error naming the binary or the config file.
  explicit SumoProcess(const SumoLaunchOptions& options);
  ~SumoProcess();
  SumoProcess(const SumoProcess&) = delete;
  SumoProcess& operator=(const SumoProcess&) = delete;

  pid_t pid() const { return pid_; }
  int port() const { return port_; }
  const std::string& log_path() const { return log_path_; }
  const std::vector<std::string>& argv() const { return argv_; }

  // Non-blocking: true while the child has not exited.
  bool running();
  // Waits up to `timeout_s` for the child to exit on its own; true if it did.
  bool wait_exit(double timeout_s);
  // "exited with status 1", "killed by signal 9", or "running".
  std::string exit_description();
  bool exited_cleanly();  // exited with status 0
  // Throws coopsim::Error quoting the log tail when the child has exited.
  void check_alive(const std::string& when);
  // The last `lines` lines of SUMO's log, joined with " | ".
  std::string log_tail(int lines = 5) const;

  // The kernel's word for the child's state now: "running", "sleeping", "stopped"
  // (SIGSTOP, or a debugger), "in disk wait", "exited"; for messages.
  std::string state_word();

  // Kill (SIGTERM, grace, SIGKILL) and reap; safe to call twice.
  void stop(double grace_s = 2.0);
  // SIGKILL and reap, for a SUMO that stopped answering: SUMO's SIGTERM handler only
  // sets a flag its TraCI loop never reads while it waits (measured, SUMO 1.15), and a
  // stopped process cannot act on SIGTERM at all, so a grace would only be waited out.
  void kill_now();

 private:
  void reap(int status);

  pid_t pid_ = -1;
  int port_ = 0;
  bool reaped_ = false;
  int status_ = 0;
  std::string log_path_, config_path_;
  std::vector<std::string> argv_;
};

}  // namespace coopsim::sim_bridge
