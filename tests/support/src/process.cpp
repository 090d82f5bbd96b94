#include "coopsim/test_support/process.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>

#include "coopsim/test_support/paths.hpp"

namespace coopsim::test_support {

namespace {

int decode_status(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

CliResult run_coopsim(const std::string& args, const std::string& env) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  CliResult r;
  const std::string cmd = (env.empty() ? "" : env + " ") + coopsim_binary() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  r.rc = decode_status(pclose(p));
  return r;
}

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A test that fails before it stops its child must not leave it running.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (!std::freopen(log.c_str(), "w", stdout)) ::_exit(126);
    ::dup2(1, 2);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_code(pid_t pid) {
  int status = 0;
  ::waitpid(pid, &status, 0);
  return decode_status(status);
}

int time_scale() {
#if defined(__SANITIZE_ADDRESS__)
  return 8;
#else
  return 1;
#endif
}

std::string scaled(int value) {
  return std::to_string(value * time_scale());
}

}  // namespace coopsim::test_support
