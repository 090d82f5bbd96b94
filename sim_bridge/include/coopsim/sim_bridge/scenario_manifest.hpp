#pragma once
// A scenario manifest: `scenarios/<name>/scenario.yaml`, the one description of a run's
// world that every subcommand takes. Any plain `.sumocfg` also works and gets the
// defaults below. Sections owned by other components (lidar, connectivity) are kept
// as YAML nodes here and parsed by their owners, so sim_bridge stays free of them.
//
//   name: urban_grid
//   sumocfg: urban_grid.sumocfg      # relative to the manifest's folder
//   step_length_s: 0.1
//   duration_steps: 600
//   seed: 42
//   cavs: {mode: count, count: 5}    # or {mode: ids, ids: [a, b]}
//                                    # or {mode: rate, rate: 0.3, seed: 7}
//   lidar: {preset: hdl64}           # raycast's LidarConfig
//   connectivity: {range_m: 70, ...} # comm's ConnectivityConfig
//   splits: {train: [0, 400], val: [400, 500], test: [500, 600]}  # half-open step ranges
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

namespace coopsim::sim_bridge {

enum class CavMode { kCount, kIds, kRate, kNearest };

struct CavSelection {
  CavMode mode = CavMode::kCount;
  int count = 5;                 // kCount: the first N vehicles to depart
  std::vector<std::string> ids;  // kIds
  double rate = 0.3;             // kRate: penetration rate in (0, 1]
  std::uint64_t seed = 7;        // kRate
  // kNearest: at step `at_step` (or the first step after it where the anchor is on the
  // road), the anchor and the count - 1 vehicles nearest to it become the CAVs: a group
  // that starts out within talking distance, in any scenario (a real city's traffic).
  std::string anchor;  // empty: the first vehicle to depart
  int at_step = 50;
};

struct StepRange {
  int begin = 0, end = 0;  // [begin, end) in steps
  bool contains(int step) const { return step >= begin && step < end; }
};

struct ScenarioManifest {
  std::string name;
  std::string manifest_path;  // empty for a plain .sumocfg
  std::string sumocfg_path;   // absolute or relative to the working directory
  double step_length_s = 0.1;
  int duration_steps = 600;
  std::uint64_t seed = 42;
  CavSelection cavs;
  YAML::Node lidar = YAML::Node(YAML::NodeType::Map);
  YAML::Node connectivity = YAML::Node(YAML::NodeType::Map);
  StepRange train{0, 400}, val{400, 500}, test{500, 600};

  // "train", "val", "test" or "" for a step outside every split.
  std::string split_of(int step) const;
};

// Loads a manifest (.yaml/.yml) or wraps a plain .sumocfg with defaults.
// Throws coopsim::Error naming the file and key on anything missing or out of range.
ScenarioManifest load_scenario(const std::string& path);

}  // namespace coopsim::sim_bridge
