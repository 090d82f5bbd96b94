#include "coopsim/dataset/resume_check.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/common/safe_name.hpp"

namespace coopsim::dataset {

namespace fs = std::filesystem;

namespace {

using Flat = std::map<std::string, std::string>;  // dotted key -> value as text

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// The settings of a data_protocol.yaml that decide its frames (not sumo_config: the
// same scenario given by another path).
Flat flat_protocol(const ScenarioProtocol& p) {
  return {{"seed", std::to_string(p.seed)},
          {"step_s", num(p.step_s)},
          {"visibility", p.visibility},
          {"lidar.channels", std::to_string(p.lidar.channels)},
          {"lidar.range", num(p.lidar.range_m)},
          {"lidar.upper_fov", num(p.lidar.upper_fov_deg)},
          {"lidar.lower_fov", num(p.lidar.lower_fov_deg)},
          {"lidar.rotation_frequency", num(p.lidar.rotation_frequency_hz)},
          {"lidar.points_per_second", std::to_string(p.lidar.points_per_second)},
          {"lidar.mount_height_m", num(p.lidar.mount_height_m)},
          {"mask_grid.x_min_m", num(p.mask_grid.x_min_m)},
          {"mask_grid.x_max_m", num(p.mask_grid.x_max_m)},
          {"mask_grid.y_min_m", num(p.mask_grid.y_min_m)},
          {"mask_grid.y_max_m", num(p.mask_grid.y_max_m)},
          {"mask_grid.cell_m", num(p.mask_grid.cell_m)}};
}

void flatten(const nlohmann::json& j, const std::string& prefix, Flat& out) {
  if (!j.is_object()) {
    out[prefix] = j.dump();
    return;
  }
  for (const auto& [k, v] : j.items()) flatten(v, prefix.empty() ? k : prefix + "." + k, out);
}

// "key: OLD on disk, now NEW" for every key whose values differ (absent on one side too).
void add_differences(const Flat& old, const Flat& now, const std::vector<std::string>& ignored,
                     const std::string& where, std::vector<std::string>& out) {
  Flat all = old;
  all.insert(now.begin(), now.end());
  for (const auto& [key, unused] : all) {
    if (std::find(ignored.begin(), ignored.end(), key) != ignored.end()) continue;
    const auto a = old.find(key), b = now.find(key);
    const std::string va = a == old.end() ? "(absent)" : a->second;
    const std::string vb = b == now.end() ? "(absent)" : b->second;
    if (va != vb) out.push_back(key + ": " + va + " in " + where + ", now " + vb);
  }
}

}  // namespace

void check_same_generation(const std::string& root, const ScenarioProtocol& protocol,
                           const std::string& config_json,
                           const std::vector<std::string>& ignored_keys) {
  std::error_code ec;
  if (!fs::is_directory(root, ec)) return;  // a new dataset
  std::vector<std::string> diffs;
  for (const auto& split : fs::directory_iterator(root)) {
    if (!split.is_directory()) continue;
    for (const auto& scen : fs::directory_iterator(split.path())) {
      if (!scen.is_directory()) continue;
      const std::string rel =
          split.path().filename().string() + "/" + scen.path().filename().string();
      if (scen.path().filename() != safe_file_component(protocol.scenario)) {  // layout.hpp
        diffs.push_back("scenario: " + scen.path().filename().string() + " in " + rel + ", now " +
                        protocol.scenario);
        continue;
      }
      const fs::path yaml = scen.path() / "data_protocol.yaml";
      if (fs::is_regular_file(yaml, ec))
        add_differences(flat_protocol(read_protocol(yaml.string())), flat_protocol(protocol), {},
                        rel + "/data_protocol.yaml", diffs);
    }
  }
  if (fs::is_regular_file(fs::path(root) / "manifest.json", ec)) {
    Flat old, now;
    flatten(nlohmann::json::parse(read_manifest(root).config_json), "", old);
    flatten(nlohmann::json::parse(config_json), "", now);
    add_differences(old, now, ignored_keys, "manifest.json", diffs);
  }
  if (diffs.empty()) return;
  std::string list;
  for (const auto& d : diffs) list += (list.empty() ? "" : "; ") + d;
  throw Error(root, "holds a dataset made with other settings, so its frames cannot be resumed (" +
                        list + "); write to another --out or remove it");
}

}  // namespace coopsim::dataset
