#pragma once
#include <unistd.h>
// Helpers of the gen-data / lidar CLI tests: run the real coopsim binary, read files.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace coopsim::agent::test {

inline std::string coopsim_binary() {
  return std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim";
}
inline std::string urban_grid() {
  return std::string(COOPSIM_SOURCE_DIR) + "/scenarios/urban_grid/scenario.yaml";
}

struct CliResult {
  int rc = -1;
  std::string output;  // stdout and stderr
};

// Runs `coopsim <args>` through the shell; args are trusted test strings.
inline CliResult run_coopsim(const std::string& args) {
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  CliResult r;
  const std::string cmd = coopsim_binary() + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// A fresh, empty folder under the build tree.
// One folder per process: ctest runs each test in its own process, in parallel with -j,
// and a shared folder would be wiped by one test while another reads it.
inline std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(COOPSIM_BINARY_DIR) / "test_out" / "agent" /
                   (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Relative path -> bytes of every regular file under root.
inline std::map<std::string, std::string> tree_bytes(const std::string& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    out[std::filesystem::relative(e.path(), root).string()] = read_bytes(e.path());
  }
  return out;
}

}  // namespace coopsim::agent::test
