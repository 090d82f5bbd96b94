// One child process of a cell: fork + exec in its own process group (so a timeout or
// a stop ends what it started too: SUMO, ddsperf, the pong process), its stdout and
// stderr in files, a wall-clock timeout (SIGTERM, then SIGKILL 5 s later).
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "bench_internal.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::jobs::bench {

namespace {
constexpr double kKillGraceS = 5.0;

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

std::string last_line(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    const auto cr = line.rfind('\r');  // a progress line rewritten in place
    if (cr != std::string::npos) line = line.substr(cr + 1);
    if (!line.empty()) last = line;
  }
  return last.size() > 500 ? last.substr(0, 500) : last;
}

void Child::start(const std::vector<std::string>& argv, const std::string& dir,
                  const std::string& stdout_path, const std::string& stderr_path, double timeout_s,
                  double memory_sample_s, const std::string& memory_csv_path) {
  stderr_path_ = stderr_path;
  timeout_s_ = timeout_s;
  timed_out_ = false;
  memory_sample_s_ = memory_sample_s;
  next_sample_s_ = 0;
  memory_.clear();
  memory_csv_.reset();
  if (memory_sample_s > 0 && !memory_csv_path.empty()) {
    std::FILE* f = std::fopen(memory_csv_path.c_str(), "w");
    if (!f) throw Error(memory_csv_path, std::string("cannot create: ") + std::strerror(errno));
    memory_csv_.reset(f, [](std::FILE* p) { std::fclose(p); });
    std::fputs("t_s,rss_mb\n", f);
    std::fflush(f);
  }
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int out = ::open(stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (out < 0 || err < 0) {
    if (out >= 0) ::close(out);
    if (err >= 0) ::close(err);
    throw Error(stdout_path, std::string("cannot create: ") + std::strerror(errno));
  }
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(out);
    ::close(err);
    throw Error("bench", std::string("fork: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    if (::chdir(dir.c_str()) != 0) _exit(126);
    ::execvp(args[0], args.data());
    const std::string why =
        std::string("cannot run ") + args[0] + ": " + std::strerror(errno) + "\n";
    (void)!::write(2, why.data(), why.size());
    _exit(127);
  }
  ::setpgid(pid, pid);  // also here: no race with a kill before the child ran setpgid
  ::close(out);
  ::close(err);
  pid_ = pid;
  started_ = std::chrono::steady_clock::now();
}

void Child::sample_memory() {
  const double t = seconds_since(started_);
  if (memory_sample_s_ <= 0 || t < next_sample_s_) return;
  next_sample_s_ = t + memory_sample_s_;
  const std::int64_t kb = process_group_rss_kb(pid_);
  if (kb <= 0) return;  // the group is already gone
  memory_.push_back({t, kb});
  if (memory_csv_) {
    std::fprintf(memory_csv_.get(), "%.3f,%.3f\n", t, kb / 1024.0);
    std::fflush(memory_csv_.get());
  }
}

void Child::kill_group(int sig) {
  if (pid_ > 0) ::kill(-pid_, sig);
}

bool Child::poll(std::string& error) {
  if (pid_ <= 0) return true;
  int status = 0;
  struct rusage ru {};
  const pid_t r = ::wait4(pid_, &status, WNOHANG, &ru);
  if (r == 0) {
    sample_memory();
    if (!timed_out_ && seconds_since(started_) > timeout_s_) {
      timed_out_ = true;
      killed_at_ = std::chrono::steady_clock::now();
      kill_group(SIGTERM);
    } else if (timed_out_ && seconds_since(killed_at_) > kKillGraceS) {
      kill_group(SIGKILL);
    }
    return false;
  }
  const pid_t pid = pid_;
  pid_ = -1;
  memory_csv_.reset();  // the series so far is on disk; finish_rep rewrites it whole
  cpu_s_ = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  ::kill(-pid, SIGKILL);  // nothing of the cell outlives it (no-op when the group is gone)
  if (r < 0) {
    error = std::string("waitpid: ") + std::strerror(errno);
    return true;
  }
  const std::string last = last_line(stderr_path_);
  char timeout_text[64];
  std::snprintf(timeout_text, sizeof timeout_text, "timed out after %.1f s", timeout_s_);
  if (timed_out_) {
    error = std::string(timeout_text) + (last.empty() ? "" : "; last stderr line: " + last);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    error.clear();
  } else if (WIFEXITED(status)) {
    error = "exit code " + std::to_string(WEXITSTATUS(status)) + (last.empty() ? "" : ": " + last);
  } else if (WIFSIGNALED(status)) {
    error = std::string("killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
            strsignal(WTERMSIG(status)) + ")" + (last.empty() ? "" : "; last stderr line: " + last);
  } else {
    error = "ended with status " + std::to_string(status);
  }
  return true;
}

}  // namespace coopsim::jobs::bench
