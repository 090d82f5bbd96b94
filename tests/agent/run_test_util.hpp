#pragma once
// Helpers of the run tests: a small, fast run config (2 CAVs, vlp32 with 180 azimuth
// steps, few steps), jsonl reading, and a DDS domain per test so parallel ctest runs
// never hear each other.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "coopsim/agent/run_config.hpp"

namespace coopsim::agent::testing {

inline std::string urban_grid() {
  return std::string(COOPSIM_SOURCE_DIR) + "/scenarios/urban_grid/scenario.yaml";
}

inline std::string fresh_dir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("coopsim_agent_" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

// A manifest over urban_grid's traffic whose two CAVs meet early: cav0 (from step 1)
// and fill11 (from step 18, ~38 m from cav0, closing). `connectivity` is the block's
// body (YAML flow map), e.g. "{range_m: 70}".
inline std::string pair_manifest(const std::string& dir,
                                 const std::string& connectivity = "{range_m: 70}") {
  const std::string path = dir + "/pair.yaml";
  std::ofstream(path) << "name: urban_grid_pair\n"
                      << "sumocfg: " << COOPSIM_SOURCE_DIR
                      << "/scenarios/urban_grid/urban_grid.sumocfg\n"
                      << "step_length_s: 0.1\nduration_steps: 600\nseed: 42\n"
                      << "cavs: {mode: ids, ids: [cav0, fill11]}\nlidar: {preset: vlp32}\n"
                      << "connectivity: " << connectivity << "\n";
  return path;
}

// Domains 190-229 belong to tests/agent (comm's tests use 101-122).
inline RunConfig small_run(const std::string& name, std::uint32_t domain, int steps = 24,
                           const std::string& connectivity = "{range_m: 70}") {
  RunConfig c;
  c.out_dir = fresh_dir(name);
  c.scenario = pair_manifest(c.out_dir, connectivity);
  c.steps = steps;
  c.lidar_preset = "vlp32";
  c.azimuth_steps = 180;
  c.domain_id = domain;
  c.domain_tag = "coopsim-agent-tests-" + name;
  c.png_frames = 0;
  c.progress = false;
  c.threads = 2;
  return c;
}

inline std::vector<nlohmann::json> read_jsonl(const std::string& path) {
  std::vector<nlohmann::json> out;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

inline nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// Link outcomes of every connectivity.jsonl line.
inline std::map<std::string, int> outcomes(const std::string& dir) {
  std::map<std::string, int> n;
  for (const auto& line : read_jsonl(dir + "/connectivity.jsonl"))
    for (const auto& l : line["links"]) ++n[l["outcome"].get<std::string>()];
  return n;
}

}  // namespace coopsim::agent::testing
