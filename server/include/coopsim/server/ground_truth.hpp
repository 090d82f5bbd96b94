#pragma once
// The ground-truth rule of a run's scorers, in one place: the embedded run's scorer
// (jobs/) and the server's DDS ingest both score an ego's perception against every
// vehicle of the step but the ego, in the ego's sensor frame, visible when a lidar of
// the step hit it (the vehicles the CAVs' clouds saw). The evaluation area is applied
// by the accumulator. (Offline eval applies the scene rule to recorded frames:
// eval_runner.cpp's union of the ego's and its partners' records.)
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

}  // namespace coopsim::server
