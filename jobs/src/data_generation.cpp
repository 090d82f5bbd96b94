// The gen-data loop: replay SUMO, cast sampled steps with missing frames, write them.
#include "coopsim/jobs/data_generation.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <set>

#include "coopsim/agent/lidar_frame.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/dataset/dataset_writer.hpp"
#include "coopsim/dataset/resume_check.hpp"
#include "coopsim/raycast/lidar_config.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "data_generation_records.hpp"

namespace coopsim::jobs {

using namespace coopsim::agent;  // jobs compose the per-CAV runtime

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

void GenDataConfig::validate() const {
  using L = Limits;
  if (scenario_path.empty()) throw UsageError("scenario", "is required");
  if (out_dir.empty()) throw UsageError("--out", "is required");
  if (max_frames < 0) throw UsageError("--frames", "must be >= 0 (0 = all)");
  if (every_steps < 1 || every_steps > L::kMaxEvery)
    throw UsageError("--every", "must be in [1, " + std::to_string(L::kMaxEvery) + "]");
  if (!(gt_range_m > 0.0 && gt_range_m <= L::kMaxRangeM))
    throw UsageError("--gt-range", "must be in (0, 1000] m");
  if (!(mask_extent_m > 0.0 && mask_extent_m <= L::kMaxMaskExtentM))
    throw UsageError("--mask-extent", "must be in (0, 1000] m");
  if (mask_size_px < 1 || mask_size_px > L::kMaxMaskPx)
    throw UsageError("--mask-size", "must be in [1, 4096] px");
  parse_vehicle_shape(vehicle_shape, "--vehicle-shape");
  if (cav_rate && !(*cav_rate > 0.0 && *cav_rate <= 1.0))
    throw UsageError("--cav-rate", "must be in (0, 1]");
  const bool split_ok = split_override.size() <= 32 &&
                        split_override.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") ==
                            std::string::npos;
  if (!split_ok)
    throw UsageError("--split", "'" + split_override + "' is not a split name ([a-z0-9_]+)");
}

std::string gen_config_json(const GenDataConfig& c, std::uint64_t seed,
                            const std::string& lidar_json) {
  // No output path and no timings: the manifest of a resumed run equals a fresh one.
  const nlohmann::json j = {
      {"scenario", c.scenario_path},
      {"every_steps", c.every_steps},
      {"split", c.split_override.empty() ? std::string("manifest") : c.split_override},
      {"max_frames", c.max_frames},
      {"seed", seed},
      {"gt_range_m", c.gt_range_m},
      {"mask_grid",
       {{"extent_m", c.mask_extent_m},
        {"size_px", c.mask_size_px},
        {"cell_m", c.mask_extent_m / c.mask_size_px},
        {"lane_width_m", c.mask_lane_width_m}}},
      {"lidar", nlohmann::json::parse(lidar_json)},
      {"vehicle_shape", c.vehicle_shape},
      {"cav_rate", c.cav_rate ? nlohmann::json(*c.cav_rate) : nlohmann::json("manifest")},
      {"frame_numbering", "simulation step"},
      {"cav_id", "instance id: first-seen index of the SUMO vehicle id"},
  };
  return j.dump();
}

GenDataStats generate_dataset(const GenDataConfig& config) {
  config.validate();
  const auto wall0 = Clock::now();
  sim_bridge::ScenarioManifest manifest = sim_bridge::load_scenario(config.scenario_path);
  if (config.cav_rate) {
    manifest.cavs.mode = sim_bridge::CavMode::kRate;
    manifest.cavs.rate = *config.cav_rate;
  }
  YamlReader lidar_yaml(
      manifest.lidar,
      manifest.manifest_path.empty() ? config.scenario_path : manifest.manifest_path, "lidar");
  const raycast::LidarConfig lidar = raycast::load_lidar_config(lidar_yaml);
  const std::uint64_t seed = config.seed.value_or(manifest.seed);
  const sim_bridge::StaticWorld static_world =
      sim_bridge::static_world_from_sumocfg(manifest.sumocfg_path);

  sim_bridge::SegConfig seg;
  seg.extent_m = config.mask_extent_m;
  seg.size_px = config.mask_size_px;
  seg.lane_width_m = config.mask_lane_width_m;
  seg.validate();

  dataset::ScenarioProtocol protocol;
  protocol.scenario = manifest.name;
  protocol.sumo_config = config.scenario_path;
  protocol.seed = seed;
  protocol.step_s = manifest.step_length_s;
  protocol.lidar = lidar_protocol(lidar, manifest.step_length_s);
  protocol.mask_grid = BevGrid::square(seg.extent_m, seg.size_px);

  // Resume keeps the frames on disk: refuse a root made with other settings before
  // writing anything (--frames only says how many are made, and the scenario path may
  // be spelt another way: its name is checked through the folders).
  const std::string config_json = gen_config_json(config, seed, lidar_config_json(lidar));
  dataset::check_same_generation(config.out_dir, protocol, config_json, {"max_frames", "scenario"});

  dataset::DatasetWriter writer(config.out_dir);
  LidarFrameCaster caster(static_world, lidar, seed,
                          parse_vehicle_shape(config.vehicle_shape, "--vehicle-shape"));
  sim_bridge::SimBridgeOptions opts;
  opts.seed = seed;
  opts.set_connection(config.sumo);
  sim_bridge::SimBridge bridge(manifest, opts);

  const int sampled_total = manifest.duration_steps / config.every_steps;
  const int total =
      config.max_frames > 0 ? std::min(config.max_frames, sampled_total) : sampled_total;
  ProgressLine progress("gen-data " + manifest.name, static_cast<std::uint64_t>(total), "frames");
  GenDataStats st;
  std::set<std::string> protocol_written;
  while (st.steps < manifest.duration_steps &&
         (config.max_frames == 0 || st.sampled_frames < config.max_frames)) {
    auto t0 = Clock::now();
    const sim_bridge::WorldState& world = bridge.step();
    st.traci_s += since(t0);
    if (bridge.ended()) break;
    ++st.steps;
    caster.observe(world);
    if (world.step % config.every_steps != 0) continue;
    std::string split = manifest.split_of(static_cast<int>(world.step));
    if (!split.empty() && !config.split_override.empty()) split = config.split_override;
    const std::vector<int> cavs = LidarFrameCaster::cav_indices(world);
    if (split.empty() || cavs.empty()) continue;
    ++st.sampled_frames;

    // Resume: cast only when some CAV's frame is missing (visibility needs them all).
    const int frame_no = static_cast<int>(world.step);
    std::vector<bool> missing;
    bool any_missing = false;
    for (const int i : cavs) {
      const auto id = caster.ids().id_of(world.vehicles[static_cast<std::size_t>(i)].id);
      missing.push_back(!writer.is_frame_complete(split, manifest.name, id, frame_no));
      any_missing = any_missing || missing.back();
    }
    if (any_missing) {
      ++st.cast_frames;
      if (protocol_written.insert(split).second) writer.write_protocol(split, protocol);
      LidarFrame frame = caster.cast(world, cavs);
      st.scene_s += frame.scene_update_s;
      st.raycast_s += frame.raycast_s;
      for (std::size_t k = 0; k < cavs.size(); ++k) {
        if (!missing[k]) {
          ++st.cav_frames_skipped;
          continue;
        }
        dataset::FrameRecord record =
            make_frame_record(world, frame, k, caster.ids(), lidar, config.gt_range_m);
        t0 = Clock::now();
        const dataset::FrameMasks masks =
            make_frame_masks(static_world, world, cavs[k], record.lidar_pose, seg);
        st.masks_s += since(t0);
        t0 = Clock::now();
        writer.write_frame(split, manifest.name, record, masks);
        st.write_s += since(t0);
        st.points += static_cast<std::int64_t>(record.cloud.size());
        ++st.cav_frames_written;
      }
    } else {
      st.cav_frames_skipped += static_cast<std::int64_t>(cavs.size());
    }
    if (config.progress) {
      char extra[96];
      std::snprintf(extra, sizeof extra, "step %lld, cast %lld, cav-frames %lld (skipped %lld)",
                    static_cast<long long>(world.step), static_cast<long long>(st.cast_frames),
                    static_cast<long long>(st.cav_frames_written),
                    static_cast<long long>(st.cav_frames_skipped));
      progress.update(static_cast<std::uint64_t>(st.sampled_frames), extra);
    }
  }
  bridge.close();
  dataset::ManifestInfo info;
  info.generator = "coopsim gen-data";
  info.generator_version = config.generator_version;
  info.seeds = {seed};
  info.config_json = config_json;
  dataset::write_manifest(config.out_dir, info);
  st.wall_s = since(wall0);
  if (config.progress) progress.finish();
  return st;
}

}  // namespace coopsim::jobs
