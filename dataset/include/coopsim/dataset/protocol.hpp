#pragma once
// Scenario-level `data_protocol.yaml` (OPV2V keeps its sensor set-up there) and the
// dataset-level `manifest.json`.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/bev_grid.hpp"

namespace coopsim::dataset {

struct LidarProtocol {
  int channels = 64;
  double range_m = 120.0;
  double upper_fov_deg = 2.0;
  double lower_fov_deg = -25.0;
  double rotation_frequency_hz = 10.0;
  int points_per_second = 1300000;
  double mount_height_m = 1.9;
};

struct ScenarioProtocol {
  std::string scenario;     // name
  std::string sumo_config;  // the .sumocfg or scenario.yaml it came from
  std::uint64_t seed = 0;
  double step_s = 0.1;
  LidarProtocol lidar;
  BevGrid mask_grid = BevGrid::square(100.0, 256);  // the _road/_lane/_vehicle masks
  // What a record's `visible_points` counts: "own_lidar" (points of that CAV's lidar,
  // coopsim >= 0.16: a scene's GT is the union over the scene's CAVs) or "any_cav"
  // (points of any CAV of the step: older datasets, read from files without the key).
  std::string visibility = kVisibilityOwnLidar;
  static constexpr const char* kVisibilityOwnLidar = "own_lidar";
  static constexpr const char* kVisibilityAnyCav = "any_cav";
};

void write_protocol(const std::string& path, const ScenarioProtocol& protocol);
ScenarioProtocol read_protocol(const std::string& path);  // Error names file and key

// manifest.json: what produced the dataset. write_manifest() scans the tree, so the
// counts are those of complete frames on disk.
struct ManifestInfo {
  std::string generator = "coopsim";
  std::string generator_version;
  std::vector<std::uint64_t> seeds;
  std::string config_json = "{}";  // the generating config, embedded as a JSON object
};

void write_manifest(const std::string& root, const ManifestInfo& info);
ManifestInfo read_manifest(const std::string& root);

}  // namespace coopsim::dataset
