#include "coopsim/sim_bridge/sumo_process.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "coopsim/common/error.hpp"
#include "log_tail.hpp"

namespace coopsim::sim_bridge {

std::string default_sumo_binary() {
  const char* env = std::getenv("COOPSIM_SUMO");
  return env != nullptr && *env != '\0' ? env : "sumo";
}

std::string resolve_executable(const std::string& binary) {
  const auto usable = [](const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
  };
  if (binary.find('/') != std::string::npos) {
    if (usable(binary)) return binary;
  } else if (const char* path = std::getenv("PATH")) {
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      const std::string candidate = (dir.empty() ? "." : dir) + "/" + binary;
      if (usable(candidate)) return candidate;
    }
  }
  throw Error("sumo binary '" + binary + "'",
              "not found or not executable (install sumo, or set --sumo / $COOPSIM_SUMO)");
}

std::vector<std::string> sumo_simulation_args(std::uint64_t seed, double step_length_s) {
  std::ostringstream step;
  step.precision(17);
  step << step_length_s;
  return {"--seed",
          std::to_string(seed),
          "--step-length",
          step.str(),
          "--collision.action",
          "warn",
          "--collision.check-junctions",
          "true",
          "--no-step-log",
          "true",
          "--verbose",
          "false",
          "--duration-log.disable",
          "true"};
}

int pick_free_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) throw Error("pick_free_port", std::string("socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof addr;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw Error("pick_free_port", "bind: " + why);
  }
  ::close(fd);
  return ntohs(addr.sin_port);
}

SumoProcess::SumoProcess(const SumoLaunchOptions& options)
    : log_path_(options.log_path), config_path_(options.sumocfg_path) {
  const std::string exe = resolve_executable(options.sumo_binary);
  if (!std::ifstream(options.sumocfg_path).good()) {
    throw Error(options.sumocfg_path, "SUMO config not readable");
  }
  port_ = options.port > 0 ? options.port : pick_free_port();
  argv_ = {exe,
           "-c",
           options.sumocfg_path,
           "--remote-port",
           std::to_string(port_),
           "--num-clients",
           std::to_string(options.num_clients)};
  const std::vector<std::string> sim = sumo_simulation_args(options.seed, options.step_length_s);
  argv_.insert(argv_.end(), sim.begin(), sim.end());
  argv_.insert(argv_.end(), options.extra_args.begin(), options.extra_args.end());

  const int log_fd = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    throw Error(log_path_, std::string("cannot write SUMO log: ") + std::strerror(errno));
  // Everything the child needs is prepared before fork(): no allocation after it.
  std::vector<char*> args;
  for (auto& a : argv_) args.push_back(a.data());
  args.push_back(nullptr);
  const pid_t parent = ::getpid();

  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(log_fd);
    throw Error("fork", std::strerror(errno));
  }
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(1);  // the parent died before prctl took effect
    ::setpgid(0, 0);
    const int null_fd = ::open("/dev/null", O_RDONLY);
    if (null_fd >= 0) ::dup2(null_fd, 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execv(args[0], args.data());
    const char msg[] = "coopsim: execv of sumo failed\n";
    ssize_t ignored = ::write(2, msg, sizeof msg - 1);
    (void)ignored;
    ::_exit(127);
  }
  ::close(log_fd);
}

SumoProcess::~SumoProcess() {
  stop();
}

void SumoProcess::reap(int status) {
  reaped_ = true;
  status_ = status;
}

bool SumoProcess::running() {
  if (pid_ <= 0 || reaped_) return false;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    reap(status);
    return false;
  }
  return r == 0;
}

bool SumoProcess::wait_exit(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (running()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

std::string SumoProcess::exit_description() {
  if (running()) return "running";
  if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) return "killed by signal " + std::to_string(WTERMSIG(status_));
  return "ended";
}

bool SumoProcess::exited_cleanly() {
  return !running() && reaped_ && WIFEXITED(status_) && WEXITSTATUS(status_) == 0;
}

void SumoProcess::check_alive(const std::string& when) {
  if (running()) return;
  throw Error(config_path_, "SUMO " + exit_description() + " " + when + "; last lines of " +
                                log_path_ + ": " + log_tail());
}

std::string SumoProcess::log_tail(int lines) const {
  return detail::log_tail(log_path_, lines);
}

std::string SumoProcess::state_word() {
  if (!running()) return "exited";
  std::ifstream stat("/proc/" + std::to_string(pid_) + "/stat");
  std::string line;
  std::getline(stat, line);
  const auto paren = line.rfind(')');  // "pid (comm) S ...": comm may hold spaces
  const char state = paren != std::string::npos && paren + 2 < line.size() ? line[paren + 2] : '?';
  switch (state) {
    case 'R':
      return "running";
    case 'S':
      return "sleeping";
    case 'T':
    case 't':
      return "stopped";
    case 'D':
      return "in disk wait";
    case 'Z':
      return "exited";
    default:
      return std::string("state ") + state;
  }
}

void SumoProcess::kill_now() {
  if (!running()) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  reap(status);
}

void SumoProcess::stop(double grace_s) {
  if (pid_ <= 0 || reaped_) return;
  if (!running()) return;
  ::kill(pid_, SIGTERM);
  if (wait_exit(grace_s)) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  reap(status);
}

}  // namespace coopsim::sim_bridge
