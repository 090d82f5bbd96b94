#pragma once
// JSON forms of scoring results: undefined values are null with a reason, never NaN.
#include <nlohmann/json.hpp>

#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/seg_iou.hpp"

namespace coopsim::server {

nlohmann::json to_json(const ApResult& r);
nlohmann::json to_json(const SegIouResult& r);
nlohmann::json to_json(const StatsSummary& s);
nlohmann::json to_json(const EvalArea& a);
std::string threshold_key(double t);  // 0.5 -> "0.5"

}  // namespace coopsim::server
