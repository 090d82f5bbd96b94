#pragma once
// The ground-truth rule of a run's scorers, in one place: the embedded run's scorer
// (jobs/) and the server's DDS ingest both score an ego's perception against every
// vehicle of the step but the ego, in the ego's sensor frame, visible when the lidar
// of the ego or of a partner whose features it used hit it: the scene rule of
// dataset/scene_ground_truth.hpp (training and offline eval), here on sumo ids. The
// evaluation area is applied by the accumulator.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"
#include "coopsim/server/ap_accumulator.hpp"

namespace coopsim::server {

struct GtVehicle {
  std::string id;
  VehicleBox box;  // world frame
};

std::vector<GtBox> step_ground_truth(const std::vector<GtVehicle>& vehicles,
                                     const std::string& ego_id, const Pose& sensor,
                                     const std::set<std::string>& visible_ids);

// The scene rule on sumo ids: the ids seen by `ego` or by one of `partners_used`.
// `seen_by_agent`: each agent's own lidar hits of the step (its perception message's
// visible_ids); a used partner without an entry contributes nothing.
std::set<std::string> scene_visible_ids(
    const std::string& ego, const std::vector<std::string>& partners_used,
    const std::map<std::string, const std::vector<std::string>*>& seen_by_agent);

}  // namespace coopsim::server
