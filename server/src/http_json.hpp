#pragma once
// JSON shapes of the HTTP API (and of the stored run totals). One place, so the
// dashboard, reports and tests read the same field names.
#include <nlohmann/json.hpp>

#include "coopsim/server/live_scorer.hpp"
#include "coopsim/server/run_store.hpp"

namespace coopsim::server {

nlohmann::json to_json(const StepMetrics& m);
nlohmann::json to_json(const BucketMetrics& b);
nlohmann::json to_json(const RunInfo& r);  // config and totals parsed back into objects
nlohmann::json to_json(const RunTotals& t);

}  // namespace coopsim::server
