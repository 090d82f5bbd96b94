#include "run_unscored.hpp"

namespace coopsim::jobs {

namespace {

std::string joined(const std::vector<std::string>& ids) {
  std::string s;
  for (const std::string& id : ids) s += (s.empty() ? "" : ",") + id;
  return s;
}

std::string in_steps(int steps) {
  return "in " + std::to_string(steps) + " step" + (steps == 1 ? "" : "s");
}

// What chose the CAVs: the command line overrides the manifest.
std::string selection_text(const agent::RunConfig& cfg, const sim_bridge::ScenarioManifest& m) {
  if (cfg.cavs) return "--cavs " + std::to_string(*cfg.cavs);
  if (cfg.cav_rate) return "--cav-rate " + std::to_string(*cfg.cav_rate);
  const std::string where = m.manifest_path.empty() ? m.sumocfg_path : m.manifest_path;
  switch (m.cavs.mode) {
    case sim_bridge::CavMode::kIds:
      return where + " cavs ids " + joined(m.cavs.ids);
    case sim_bridge::CavMode::kRate:
      return where + " cavs rate " + std::to_string(m.cavs.rate);
    case sim_bridge::CavMode::kNearest:
      return where + " cavs nearest " + std::to_string(m.cavs.count) + " at step " +
             std::to_string(m.cavs.at_step);
    case sim_bridge::CavMode::kCount:
      break;
  }
  return where + " cavs count " + std::to_string(m.cavs.count);
}

}  // namespace

std::string unscored_run_cause(const agent::RunConfig& cfg, const sim_bridge::ScenarioManifest& m,
                               std::uint32_t cavs_seen, std::size_t cav_steps_scored,
                               int steps_done) {
  if (cav_steps_scored > 0) return "";
  const bool from_manifest = !cfg.cavs && !cfg.cav_rate;
  if (cavs_seen == 0) {
    if (from_manifest && m.cavs.mode == sim_bridge::CavMode::kCount && m.cavs.count == 0)
      return "no CAVs: " + selection_text(cfg, m) + ", so no CAV-step was scored";
    if (from_manifest && m.cavs.mode == sim_bridge::CavMode::kIds)
      return selection_text(cfg, m) + " never appeared in SUMO " + in_steps(steps_done) +
             ", so no CAV-step was scored";
    return "no CAVs: " + selection_text(cfg, m) + " chose no vehicle " + in_steps(steps_done) +
           ", so no CAV-step was scored";
  }
  return "no CAV-step scored: " + std::to_string(cavs_seen) + " CAV(s) seen " +
         in_steps(steps_done) + " but none of their perception reached the scorer";
}

}  // namespace coopsim::jobs
