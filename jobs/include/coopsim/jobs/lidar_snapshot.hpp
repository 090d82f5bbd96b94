#pragma once
// `coopsim lidar`: the lidar of every CAV (or one named vehicle) at one step, for
// looking at: per vehicle a PCD (dataset's codec, as gen-data writes) and a BEV PNG
// coloured by label, plus out_dir/lidar.json (vehicle, poses, points, per-label counts,
// visibility; timings under their own key, the only part that differs between two
// runs with the same seed). Throws coopsim::Error naming the scenario or option.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "coopsim/sim_bridge/sumo_connection.hpp"

namespace coopsim::jobs {

struct LidarSnapshotConfig {
  std::string scenario;
  int step = 0;         // >= 1, within the scenario's duration
  std::string vehicle;  // empty: every CAV
  std::string out_dir;
  std::string vehicle_shape = "box";  // box | car
  std::optional<std::uint64_t> seed;  // default: the manifest's
  sim_bridge::SumoConnection sumo;    // libsumo by default
};

// Returns lidar.json's content (also written).
nlohmann::json run_lidar_snapshot(const LidarSnapshotConfig& config);

}  // namespace coopsim::jobs
