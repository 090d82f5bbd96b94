#pragma once
// The real `coopsim` binary as the tests' subject: run to completion with its output
// captured, or spawned as a child process with its output in a log file.
#include <sys/types.h>

#include <string>
#include <vector>

namespace coopsim::test_support {

struct CliResult {
  int rc = -1;         // exit code; 128 + signal when killed
  std::string output;  // stdout and stderr
};

// Runs `[env] coopsim <args>` through the shell (trusted test strings); `env` is a
// prefix such as "COOPSIM_MAX_ISA=avx2". Sets SUMO_HOME when unset.
CliResult run_coopsim(const std::string& args, const std::string& env = "");

// fork + exec of argv (argv[0] a path or a name on PATH), stdout and stderr to `log`.
pid_t spawn(const std::vector<std::string>& argv, const std::string& log);
int wait_code(pid_t pid);  // exit code, or 128 + signal

// Sanitizer builds run several times slower: deadlines of multi-process tests scale by
// this (8 under ASan, else 1), so those builds check the same equalities.
int time_scale();
std::string scaled(int value);  // value * time_scale(), as text for an argument

}  // namespace coopsim::test_support
