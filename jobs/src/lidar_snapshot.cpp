// The lidar snapshot behind `coopsim lidar`: the lidar of
// every CAV (or one named vehicle) at one step, for looking at: per vehicle a PCD
// (dataset's codec, the format gen-data writes, so the same tools read both) and a BEV
// PNG coloured by label (raycast's renderer), plus lidar.json (vehicle, poses, points,
// per-label counts, visibility; timings under their own key, the only part that
// differs between two runs with the same seed).
#include "coopsim/jobs/lidar_snapshot.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "coopsim/agent/lidar_frame.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/safe_name.hpp"
#include "coopsim/common/yaml_config.hpp"
#include "coopsim/dataset/pcd_io.hpp"
#include "coopsim/raycast/cloud_io.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"

namespace coopsim::jobs {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

nlohmann::json pose_json(const Pose& p) {
  return {{"x_m", p.x_m},
          {"y_m", p.y_m},
          {"z_m", p.z_m},
          {"yaw_deg", rad_to_deg(p.yaw_rad)},
          {"pitch_deg", rad_to_deg(p.pitch_rad)},
          {"roll_deg", rad_to_deg(p.roll_rad)}};
}

nlohmann::json label_counts(const PointCloud& cloud) {
  static const char* kNames[] = {"none", "road", "lane_marking", "terrain", "building", "vehicle"};
  std::int64_t n[6] = {0, 0, 0, 0, 0, 0};
  for (const auto l : cloud.label) {
    if (l < 6) ++n[l];
  }
  nlohmann::json j = nlohmann::json::object();
  for (int i = 0; i < 6; ++i) j[kNames[i]] = n[i];
  return j;
}

}  // namespace

nlohmann::json run_lidar_snapshot(const LidarSnapshotConfig& a) {
  const auto manifest = sim_bridge::load_scenario(a.scenario);
  const std::string origin = manifest.manifest_path.empty() ? a.scenario : manifest.manifest_path;
  if (a.step < 1) throw UsageError("--step", "must be >= 1");
  if (a.step > manifest.duration_steps) {
    throw Error(origin, "--step " + std::to_string(a.step) + " is beyond the scenario's end (" +
                            std::to_string(manifest.duration_steps) + " steps)");
  }
  YamlReader lidar_yaml(manifest.lidar, origin, "lidar");
  const raycast::LidarConfig lidar = raycast::load_lidar_config(lidar_yaml);
  const std::uint64_t seed = a.seed.value_or(manifest.seed);
  create_output_dir(a.out_dir);

  agent::LidarFrameCaster caster(sim_bridge::static_world_from_sumocfg(manifest.sumocfg_path),
                                 lidar, seed,
                                 agent::parse_vehicle_shape(a.vehicle_shape, "--vehicle-shape"));
  sim_bridge::SimBridgeOptions opts;
  opts.seed = seed;
  opts.set_connection(a.sumo);
  sim_bridge::SimBridge bridge(manifest, opts);
  auto t0 = Clock::now();
  const sim_bridge::WorldState* world = nullptr;
  while (world == nullptr || world->step < a.step) {
    world = &bridge.step();
    if (bridge.ended()) {
      throw Error(origin, "SUMO ended the simulation at step " + std::to_string(world->step) +
                              ", before --step " + std::to_string(a.step));
    }
    caster.observe(*world);
  }
  const double traci_s = since(t0);

  std::vector<int> sensors;
  if (a.vehicle.empty()) {
    sensors = agent::LidarFrameCaster::cav_indices(*world);
    if (sensors.empty()) throw Error(origin, "no CAV at step " + std::to_string(a.step));
  } else {
    for (std::size_t i = 0; i < world->vehicles.size(); ++i) {
      if (world->vehicles[i].id == a.vehicle) sensors.push_back(static_cast<int>(i));
    }
    if (sensors.empty()) {
      throw Error("--vehicle", "unknown vehicle id '" + a.vehicle + "' at step " +
                                   std::to_string(a.step) + " (" +
                                   std::to_string(world->vehicles.size()) + " vehicles there)");
    }
  }
  agent::LidarFrame frame = caster.cast(*world, sensors);

  t0 = Clock::now();
  nlohmann::json vehicles = nlohmann::json::array();
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const auto& v = world->vehicles[static_cast<std::size_t>(sensors[k])];
    // SUMO ids may hold '/' or be "..": the file name is the id made safe.
    const std::string name = safe_file_component(v.id);
    const std::string stem = (std::filesystem::path(a.out_dir) / name).string();
    dataset::write_pcd(stem + ".pcd", frame.clouds[k]);
    raycast::save_bev_png(stem + "_bev.png", frame.clouds[k]);
    vehicles.push_back({{"vehicle", v.id},
                        {"instance_id", frame.sensor_ids[k]},
                        {"is_cav", v.is_cav},
                        {"pose", pose_json(v.box.pose)},
                        {"lidar_pose", pose_json(raycast::sensor_pose(v.box, lidar))},
                        {"points", frame.clouds[k].size()},
                        {"label_counts", label_counts(frame.clouds[k])},
                        {"pcd", name + ".pcd"},
                        {"bev_png", name + "_bev.png"}});
  }
  nlohmann::json visible = nlohmann::json::object();
  for (const auto& v : world->vehicles) {
    const auto n = frame.visible(caster.ids().id_of(v.id));
    if (n > 0) visible[v.id] = n;
  }
  const nlohmann::json j = {
      {"scenario", manifest.name},
      {"step", world->step},
      {"sim_time_s", world->sim_time_s},
      {"seed", seed},
      {"vehicle_shape", a.vehicle_shape},
      {"rays_per_sweep", lidar.rays_per_sweep()},
      {"vehicles", vehicles},
      {"visible_points", visible},
      {"timings_s",
       {{"traci", traci_s},
        {"scene_update", frame.scene_update_s},
        {"raycast", frame.raycast_s},
        {"write", since(t0)}}},
  };
  bridge.close();
  const std::string path = (std::filesystem::path(a.out_dir) / "lidar.json").string();
  std::ofstream f(path);
  f << j.dump(2) << "\n";
  if (!f) throw Error(path, "cannot write");
  return j;
}

}  // namespace coopsim::jobs
