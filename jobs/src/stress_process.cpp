// A stress run's child process, measured from outside: CPU time from /proc/<pid>/stat
// while it runs (every thread of it), peak memory from VmHWM, and both final from
// wait4's rusage (ru_maxrss is the peak resident set, in KiB).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "stress_parts.hpp"

namespace coopsim::jobs::stress {

namespace {

double tv_s(const timeval& t) {
  return static_cast<double>(t.tv_sec) + t.tv_usec * 1e-6;
}

// utime + stime of a live process in seconds; < 0 when /proc has no such process.
double proc_cpu_s(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const size_t close = s.rfind(')');  // the command name may hold spaces
  if (close == std::string::npos) return -1.0;
  std::istringstream rest(s.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {  // field 3 is the state
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

long proc_hwm_kb(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

}  // namespace

Child::Child(std::string role, const std::vector<std::string>& argv, std::string log)
    : role_(std::move(role)), log_(std::move(log)) {
  if (argv.empty()) throw Error("coopsim stress: " + role_, "no command");
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(log_, std::string("cannot open the log: ") + std::strerror(errno));
  pid_ = ::fork();
  if (pid_ < 0) {
    ::close(fd);
    throw Error("coopsim stress: " + role_, std::string("fork: ") + std::strerror(errno));
  }
  if (pid_ == 0) {
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::setpgid(0, 0);  // its own group: a terminal's Ctrl-C reaches the sweep, which stops it
    ::execvp(args[0], args.data());
    std::fprintf(stderr, "cannot run %s: %s\n", args[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(fd);
}

Child::~Child() {
  if (exit_code_ < 0) kill_now();
}

void Child::reap(int status, const struct rusage& ru) {
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  final_cpu_s_ = tv_s(ru.ru_utime) + tv_s(ru.ru_stime);
  peak_rss_kb_ = std::max(peak_rss_kb_, static_cast<long>(ru.ru_maxrss));
}

bool Child::running() {
  if (exit_code_ >= 0) return false;
  int status = 0;
  struct rusage ru {};
  const pid_t r = ::wait4(pid_, &status, WNOHANG, &ru);
  if (r == pid_) {
    reap(status, ru);
    return false;
  }
  return true;
}

double Child::cpu_s() {
  if (!running()) return final_cpu_s_;
  const double s = proc_cpu_s(pid_);
  return s >= 0 ? s : final_cpu_s_;
}

void Child::sample_memory() {
  if (running()) peak_rss_kb_ = std::max(peak_rss_kb_, proc_hwm_kb(pid_));
}

void Child::kill_now() {
  if (exit_code_ >= 0) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  struct rusage ru {};
  if (::wait4(pid_, &status, 0, &ru) == pid_) reap(status, ru);
}

}  // namespace coopsim::jobs::stress
