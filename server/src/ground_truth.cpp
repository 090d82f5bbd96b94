#include "coopsim/server/ground_truth.hpp"

namespace coopsim::server {

std::vector<GtBox> step_ground_truth(const std::vector<GtVehicle>& vehicles,
                                     const std::string& ego_id, const Pose& sensor,
                                     const std::set<std::string>& visible_ids) {
  std::vector<GtBox> out;
  out.reserve(vehicles.size());
  for (const GtVehicle& v : vehicles) {
    if (v.id == ego_id) continue;
    out.push_back(GtBox{to_sensor_box(v.box, sensor), visible_ids.count(v.id) != 0});
  }
  return out;
}

std::set<std::string> scene_visible_ids(
    const std::string& ego, const std::vector<std::string>& partners_used,
    const std::map<std::string, const std::vector<std::string>*>& seen_by_agent) {
  std::set<std::string> out;
  auto add = [&](const std::string& agent) {
    const auto it = seen_by_agent.find(agent);
    if (it != seen_by_agent.end() && it->second) out.insert(it->second->begin(), it->second->end());
  };
  add(ego);
  for (const std::string& p : partners_used) add(p);
  return out;
}

}  // namespace coopsim::server
