// The per-count manifest of a stress run: the scenario's manifest with its CAVs cut to
// the first N ids. Known ids let the agent processes be given their CAVs by name, and
// the first N of a scenario ordered for it (scenarios/city_500_stress: nearest the
// centre first) are one group within talking range for every N.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "stress_parts.hpp"

namespace coopsim::jobs::stress {

namespace fs = std::filesystem;

std::vector<std::string> scenario_cav_ids(const std::string& scenario, int needed) {
  const sim_bridge::ScenarioManifest m = sim_bridge::load_scenario(scenario);
  if (m.manifest_path.empty())
    throw Error(scenario, "coopsim stress needs a scenario manifest (.yaml) listing CAV ids");
  if (m.cavs.mode != sim_bridge::CavMode::kIds)
    throw Error(scenario + ": cavs",
                "coopsim stress needs {mode: ids, ids: [...]} (the agent processes are given "
                "their CAVs by id), e.g. scenarios/city_500_stress/scenario.yaml");
  if (static_cast<int>(m.cavs.ids.size()) < needed)
    throw Error(scenario + ": cavs", "lists " + std::to_string(m.cavs.ids.size()) +
                                         " CAV ids; --cavs asks for " + std::to_string(needed));
  return m.cavs.ids;
}

void write_count_manifest(const std::string& scenario, const std::vector<std::string>& ids,
                          const std::string& path) {
  YAML::Node root = YAML::LoadFile(scenario);
  const fs::path dir = fs::absolute(scenario).parent_path();
  root["sumocfg"] = (dir / root["sumocfg"].as<std::string>()).lexically_normal().string();
  YAML::Node cavs(YAML::NodeType::Map);
  cavs["mode"] = "ids";
  for (const std::string& id : ids) cavs["ids"].push_back(id);
  root["cavs"] = cavs;
  YAML::Emitter e;
  e << root;
  std::ofstream f(path);
  f << "# coopsim stress: " << scenario << " with its first " << ids.size() << " CAVs\n"
    << e.c_str() << '\n';
  if (!f) throw Error(path, "cannot write the count's manifest");
}

}  // namespace coopsim::jobs::stress
