#pragma once
// A plain text list of vehicle boxes for `coopsim world render --vehicles` and the
// golden-mask test: one vehicle per line, `x_m y_m yaw_deg length_m width_m [height_m]`
// (spaces or commas), world frame, box centre; '#' starts a comment.
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge {

// Throws coopsim::Error("<file>:<line>", ...) on a malformed line or a size <= 0.
std::vector<VehicleBox> read_vehicle_boxes(const std::string& path);

}  // namespace coopsim::sim_bridge
