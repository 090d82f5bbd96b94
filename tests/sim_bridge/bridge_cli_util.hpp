#pragma once
// The `coopsim` binary as a child of a CLI test, and the SUMO child it starts: spawn
// with the output in a file, exit codes, /proc reads of the process tree and states,
// waits for a file to grow (the run is stepping).
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace coopsim::sim_bridge::testing {

namespace fs = std::filesystem;
inline const std::string kCoopsim = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim";

struct Child {
  pid_t pid = -1;
  std::string output_path;
};

inline Child spawn(const std::vector<std::string>& args, const std::string& out_file) {
  std::vector<std::string> argv = {kCoopsim};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c;
  for (auto& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A test that fails before it stops its child must not leave a run going forever.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    std::FILE* f = std::freopen(out_file.c_str(), "w", stdout);
    (void)f;
    ::dup2(1, 2);
    ::execv(c[0], c.data());
    ::_exit(127);
  }
  return {pid, out_file};
}

inline int wait_exit_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The parent pid and state letter from /proc/<pid>/stat ("pid (comm) S ppid ...").
inline bool read_stat(pid_t pid, char& state, pid_t& ppid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return false;
  const auto close_paren = line.rfind(')');
  if (close_paren == std::string::npos) return false;
  std::istringstream rest(line.substr(close_paren + 1));
  return static_cast<bool>(rest >> state >> ppid);
}

// The SUMO child of `pid`, waiting until it is there (scans /proc for its ppid).
inline pid_t sumo_child_of(pid_t pid) {
  for (int i = 0; i < 250; ++i) {
    for (const auto& entry : fs::directory_iterator("/proc")) {
      const std::string name = entry.path().filename().string();
      if (name.find_first_not_of("0123456789") != std::string::npos) continue;
      char state = 0;
      pid_t ppid = 0;
      const pid_t child = static_cast<pid_t>(std::stol(name));
      if (read_stat(child, state, ppid) && ppid == pid) return child;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

inline bool dead(pid_t pid) {
  char state = 0;
  pid_t ppid = 0;
  if (!read_stat(pid, state, ppid)) return true;  // gone (reaped)
  return state == 'Z' || state == 'X';            // exited, waiting for a reaper
}

inline bool becomes_dead(pid_t pid, double timeout_s) {
  for (int i = 0; i < timeout_s * 50; ++i) {
    if (dead(pid)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

// Waits until `path` has more than `bytes` bytes: the run is stepping.
inline bool grows_past(const std::string& path, std::uintmax_t bytes, double timeout_s) {
  for (int i = 0; i < timeout_s * 50; ++i) {
    std::error_code ec;
    if (fs::file_size(path, ec) > bytes && !ec) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace coopsim::sim_bridge::testing
