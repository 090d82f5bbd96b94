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

}  // namespace coopsim::server
