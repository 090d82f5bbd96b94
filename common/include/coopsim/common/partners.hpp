#pragma once
// Which CAVs are an ego's partners: one rule for training (core_model), evaluation
// (server's scene GT, apps' eval) so that what a model fuses and what it is scored
// against are the same agents.
#include <cstddef>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim {

// Indices into `candidates` of the partners of an ego at `ego`: within range_m (2D
// distance of the poses), nearest first, at most max_partners; ties keep input order.
std::vector<std::size_t> select_partners(const Pose& ego, const std::vector<Pose>& candidates,
                                         double range_m, int max_partners);

}  // namespace coopsim
