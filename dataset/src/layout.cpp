#include "coopsim/dataset/layout.hpp"

#include <cstdio>
#include <filesystem>

#include "coopsim/common/safe_name.hpp"

namespace coopsim::dataset {

namespace fs = std::filesystem;

std::string frame_stem(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d", frame);
  return buf;
}

std::string scenario_dir(const std::string& root, const std::string& split,
                         const std::string& scenario) {
  // Both come from outside (the manifest's `name`, --split): one path component each,
  // so "../x" or "a/b" can neither leave the root nor make a subfolder. A name that is
  // already safe maps to itself, so the folder names a reader lists come back unchanged.
  return (fs::path(root) / safe_file_component(split) / safe_file_component(scenario)).string();
}

std::string cav_dir(const std::string& root, const std::string& split, const std::string& scenario,
                    std::int64_t cav_id) {
  return (fs::path(scenario_dir(root, split, scenario)) / std::to_string(cav_id)).string();
}

std::string frame_file(const std::string& root, const std::string& split,
                       const std::string& scenario, std::int64_t cav_id, int frame,
                       const std::string& suffix) {
  return (fs::path(cav_dir(root, split, scenario, cav_id)) / (frame_stem(frame) + suffix)).string();
}

bool is_frame_complete(const std::string& root, const std::string& split,
                       const std::string& scenario, std::int64_t cav_id, int frame) {
  std::error_code ec;
  return fs::is_regular_file(frame_file(root, split, scenario, cav_id, frame, ".yaml"), ec) &&
         fs::is_regular_file(frame_file(root, split, scenario, cav_id, frame, ".pcd"), ec);
}

}  // namespace coopsim::dataset
