#include "torch_forward.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

namespace coopsim::cli {

// The descriptions are the commands' own (apps/cmd_<name>.cpp); --help shows them.
const TorchCommand kTorchCommands[] = {
    {"run", "Closed-loop cooperative perception run (embedded)"},
    {"agent", "CAV agents of a distributed run (one DDS domain)"},
    {"eval", "Score a method offline on a dataset split (AP, IoU, bytes)"},
    {"train", "Train a fusion method on a dataset (OPV2V layout)"},
    {"gen-data", "Generate an OPV2V-layout dataset (lidar, labels, ground truth, BEV masks)"},
    {"lidar", "Raycast the CAVs (or one vehicle) at one step"},
};
const int kTorchCommandCount = static_cast<int>(sizeof kTorchCommands / sizeof kTorchCommands[0]);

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
  for (int k = 0; k < kTorchCommandCount; ++k)
    if (command == kTorchCommands[k].name) return true;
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
