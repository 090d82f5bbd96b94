#pragma once
// The dataset generator behind `coopsim gen-data`: runs a scenario headless, casts
// every CAV's lidar on each sampled step (every `every_steps` steps) in one parallel
// pass, and writes the OPV2V layout with dataset's writer:
//
//   DIR/<split>/<scenario>/<cav_id>/<frame:06d>.pcd|.yaml|_road.png|_lane.png|_vehicle.png
//   DIR/<split>/<scenario>/data_protocol.yaml, DIR/manifest.json
//
// frame = the simulation step; split = the manifest's split of that step, or
// split_override for every step in a split (steps in no split are not written); cav_id = the CAV's instance id (world_scene.hpp), also its
// id in the other CAVs' ground truth. Ground truth: every other vehicle within
// gt_range_m of the CAV, with visible_points from all CAVs' clouds of the step.
//
// Resumable: SUMO replays from step 0 (deterministic for the seed) and only sampled
// steps with a missing CAV frame are cast and written; the writer's atomic renames
// mean a killed run never leaves a frame that reads as whole. manifest.json holds no
// timings, so a resumed run ends byte for byte equal to an uninterrupted one.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "coopsim/sim_bridge/sumo_connection.hpp"

namespace coopsim::jobs {

// Defaults and limits in one place (validate()).
struct GenDataConfig {
  std::string scenario_path;        // manifest .yaml or .sumocfg
  sim_bridge::SumoConnection sumo;  // libsumo by default
  std::string out_dir;
  int max_frames = 0;   // sampled steps with CAVs to produce; 0 = to the scenario's end
  int every_steps = 5;  // sample every K simulation steps (K = 5: 2 Hz at 0.1 s)
  std::optional<std::uint64_t> seed;  // SUMO --seed and lidar noise; default: manifest
  // Overrides the manifest's CAV selection with a penetration rate in (0, 1] (seeded
  // by vehicle id, so it is the same set every run): training data wants more CAVs
  // near each other than a scenario's few named ones, or fusion has little to learn.
  std::optional<double> cav_rate;
  double gt_range_m = 120.0;  // ground-truth radius around each CAV
  // The BEV mask grid: by default the model's input grid (BevGrid{}: 256 px over
  // 102.4 m), so the segmentation head trains on the grid it sees.
  double mask_extent_m = 102.4;
  int mask_size_px = 256;
  // 0.8 m = 2 cells of the default grid: a 1-cell (0.2 m painted) line was never learnt
  // (lane IoU 0.000 for every method, weights/README.md); lanes are marking regions.
  double mask_lane_width_m = 0.8;
  // Non-empty: every sampled step inside any of the manifest's splits is written to
  // this split instead (a held-out SUMO seed is one whole split: `--seed 101 --split
  // test`), so no step of a held-out seed trains anything.
  std::string split_override;
  // What the lidar sees of a vehicle: "box" (its ground-truth box) or "car" (raycast's
  // coarse car shape inside the box). Boxes by default: the scene the model was specified on.
  std::string vehicle_shape = "box";
  std::string generator_version = "unknown";
  bool progress = true;  // the stderr ProgressLine

  struct Limits {
    static constexpr int kMaxEvery = 100000;
    static constexpr double kMaxRangeM = 1000.0;
    static constexpr double kMaxMaskExtentM = 1000.0;
    static constexpr int kMaxMaskPx = 4096;
  };
  void validate() const;  // coopsim::UsageError naming the option
};

// Where the time went (seconds of wall time per stage) and what was done.
struct GenDataStats {
  std::int64_t steps = 0;           // simulation steps run
  std::int64_t sampled_frames = 0;  // sampled steps with at least one CAV in a split
  std::int64_t cast_frames = 0;     // of those, cast and written (not already complete)
  std::int64_t cav_frames_written = 0, cav_frames_skipped = 0;
  std::int64_t points = 0;  // points written
  double traci_s = 0.0, scene_s = 0.0, raycast_s = 0.0, masks_s = 0.0, write_s = 0.0;
  double wall_s = 0.0;
};

// Runs the whole generation; throws coopsim::Error (bad scenario file, SUMO failure,
// write failure) naming what and where.
GenDataStats generate_dataset(const GenDataConfig& config);

// The generating config as JSON text (manifest.json's `config`), exposed for tests.
std::string gen_config_json(const GenDataConfig& config, std::uint64_t seed,
                            const std::string& lidar_json);

}  // namespace coopsim::jobs
