#pragma once
// Which checkpoint a run uses when --weights is not given: the shipped weights of the
// method (weights/<method>.pt; `late` runs none's single-agent network, so it uses
// weights/none.pt - core_model accepts either method's checkpoint for the other), looked up
// in the working directory, then next to the source tree the binary was built from.
// "random" asks for the seeded random init explicitly.
#include <spdlog/spdlog.h>

#include <filesystem>
#include <string>

namespace coopsim::cli {

inline std::string resolve_weights(const std::string& given, const std::string& method) {
  if (given == "random") return "";
  if (!given.empty()) return given;
  const std::string file = (method == "late" ? std::string("none") : method) + ".pt";
  for (const std::filesystem::path& dir :
       {std::filesystem::path("weights"), std::filesystem::path(COOPSIM_SOURCE_DIR) / "weights"}) {
    if (std::filesystem::exists(dir / file)) {
      spdlog::info("using shipped weights {}", (dir / file).string());
      return (dir / file).string();
    }
  }
  spdlog::warn("no shipped weights for method '{}' (weights/{}): the model is untrained", method,
               file);
  return "";
}

}  // namespace coopsim::cli
