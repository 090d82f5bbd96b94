#include "coopsim/dataset/protocol.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/yaml_config.hpp"
#include "coopsim/dataset/dataset_reader.hpp"

namespace coopsim::dataset {

void write_protocol(const std::string& path, const ScenarioProtocol& p) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "scenario" << YAML::Value << p.scenario;
  e << YAML::Key << "sumo_config" << YAML::Value << p.sumo_config;
  e << YAML::Key << "seed" << YAML::Value << p.seed;
  e << YAML::Key << "step_s" << YAML::Value << p.step_s;
  e << YAML::Key << "visibility" << YAML::Value << p.visibility;
  // Lidar keys as OPV2V's data_protocol names them, units in the comment of FRAMES.md.
  e << YAML::Key << "lidar" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "channels" << YAML::Value << p.lidar.channels;
  e << YAML::Key << "range" << YAML::Value << p.lidar.range_m;
  e << YAML::Key << "upper_fov" << YAML::Value << p.lidar.upper_fov_deg;
  e << YAML::Key << "lower_fov" << YAML::Value << p.lidar.lower_fov_deg;
  e << YAML::Key << "rotation_frequency" << YAML::Value << p.lidar.rotation_frequency_hz;
  e << YAML::Key << "points_per_second" << YAML::Value << p.lidar.points_per_second;
  e << YAML::Key << "mount_height_m" << YAML::Value << p.lidar.mount_height_m;
  e << YAML::EndMap;
  e << YAML::Key << "mask_grid" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "x_min_m" << YAML::Value << p.mask_grid.x_min_m;
  e << YAML::Key << "x_max_m" << YAML::Value << p.mask_grid.x_max_m;
  e << YAML::Key << "y_min_m" << YAML::Value << p.mask_grid.y_min_m;
  e << YAML::Key << "y_max_m" << YAML::Value << p.mask_grid.y_max_m;
  e << YAML::Key << "cell_m" << YAML::Value << p.mask_grid.cell_m;
  e << YAML::EndMap << YAML::EndMap;
  write_file_atomic(path, std::string(e.c_str()) + "\n");
}

ScenarioProtocol read_protocol(const std::string& path) {
  YamlReader r = YamlReader::load_file(path);
  ScenarioProtocol p;
  r.require("scenario", p.scenario);
  r.get("sumo_config", p.sumo_config);
  r.get("seed", p.seed);
  r.get("step_s", p.step_s, 1e-4, 10.0);
  p.visibility = ScenarioProtocol::kVisibilityAnyCav;  // files written before the key
  r.get("visibility", p.visibility);
  if (p.visibility != ScenarioProtocol::kVisibilityOwnLidar &&
      p.visibility != ScenarioProtocol::kVisibilityAnyCav)
    throw Error(path + ": visibility", "'" + p.visibility + "' is not own_lidar or any_cav");
  YamlReader l = r.child("lidar");
  l.get("channels", p.lidar.channels, 1, 1024);
  l.get("range", p.lidar.range_m, 1.0, 1000.0);
  l.get("upper_fov", p.lidar.upper_fov_deg, -90.0, 90.0);
  l.get("lower_fov", p.lidar.lower_fov_deg, -90.0, 90.0);
  l.get("rotation_frequency", p.lidar.rotation_frequency_hz, 0.1, 1000.0);
  l.get("points_per_second", p.lidar.points_per_second, 1, 100000000);
  l.get("mount_height_m", p.lidar.mount_height_m, 0.0, 10.0);
  l.finish();
  YamlReader g = r.child("mask_grid");
  g.require("x_min_m", p.mask_grid.x_min_m);
  g.require("x_max_m", p.mask_grid.x_max_m);
  g.require("y_min_m", p.mask_grid.y_min_m);
  g.require("y_max_m", p.mask_grid.y_max_m);
  g.require("cell_m", p.mask_grid.cell_m);
  g.finish();
  r.finish();
  if (!(p.mask_grid.cell_m > 0) || p.mask_grid.cols() < 1 || p.mask_grid.rows() < 1)
    throw Error(path + ": mask_grid", "empty grid or cell_m <= 0");
  return p;
}

void write_manifest(const std::string& root, const ManifestInfo& info) {
  nlohmann::json j;
  j["format"] = "opv2v";
  j["generator"] = info.generator;
  j["generator_version"] = info.generator_version;
  j["seeds"] = info.seeds;
  try {
    j["config"] = nlohmann::json::parse(info.config_json);
  } catch (const nlohmann::json::exception& e) {
    throw Error(root + "/manifest.json", std::string("config is not valid JSON: ") + e.what());
  }
  DatasetReader reader(root);
  std::size_t total = 0;
  nlohmann::json splits = nlohmann::json::object();
  for (const auto& split : reader.splits()) {
    for (const auto& scenario : reader.scenarios(split)) {
      nlohmann::json s;
      s["cavs"] = nlohmann::json::array();
      for (const auto cav : reader.cavs(split, scenario)) {
        const auto frames = reader.frames(split, scenario, cav);
        total += frames.size();
        s["cavs"].push_back(
            {{"id", cav},
             {"frames", frames.size()},
             {"incomplete_frames", reader.incomplete_frames(split, scenario, cav).size()}});
      }
      splits[split][scenario] = s;
    }
  }
  j["splits"] = splits;
  j["total_cav_frames"] = total;
  write_file_atomic((std::filesystem::path(root) / "manifest.json").string(), j.dump(2) + "\n");
}

ManifestInfo read_manifest(const std::string& root) {
  const std::string path = (std::filesystem::path(root) / "manifest.json").string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(path));
    ManifestInfo info;
    info.generator = j.at("generator").get<std::string>();
    info.generator_version = j.at("generator_version").get<std::string>();
    info.seeds = j.at("seeds").get<std::vector<std::uint64_t>>();
    info.config_json = j.at("config").dump();
    return info;
  } catch (const nlohmann::json::exception& e) {
    throw Error(path, std::string("bad manifest: ") + e.what());
  }
}

}  // namespace coopsim::dataset
