#include "torch_forward.hpp"

#include "commands.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace coopsim::cli {

bool needs_torch_binary(int argc, char** argv) {
  int i = 1;
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--log-level") {
      ++i;  // its value
      continue;
    }
    if (!a.empty() && a[0] == '-') continue;  // a global flag
    break;
  }
  if (i >= argc) return false;
  const std::string command = argv[i];
  for (const TorchCommand& c : kTorchCommands)
    if (command == c.name) return true;
  if (command != "bridge") return false;
  for (int j = i + 1; j < argc; ++j) {
    const std::string a = argv[j];
    if (a == "--domain" || a.rfind("--domain=", 0) == 0) return true;
  }
  return false;
}

std::string exec_torch_binary(int argc, char** argv) {
  std::string path;
  if (const char* env = std::getenv("COOPSIM_TORCH_BINARY"); env != nullptr && *env != '\0') {
    path = env;
  } else {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) return "cannot find this executable (/proc/self/exe): " + ec.message();
    path = (self.parent_path() / "coopsim-torch").string();
  }
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  ::execv(path.c_str(), args.data());
  return "cannot run " + path + ": " + std::strerror(errno) +
         " (it is built next to coopsim: cmake --build --preset release)";
}

}  // namespace coopsim::cli
