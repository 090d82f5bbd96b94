#pragma once
// `coopsim run` in one process: SUMO as a child, every CAV agent, the scorer; DDS
// (one shared participant) carries every message between them.
//
// Writes as it goes into config.out_dir: perception.jsonl, connectivity.jsonl and
// timings.jsonl (one line per agent and step, flushed per step), bev_<step>_<cav>.png,
// and summary.json at the end - also when `stop` becomes true (SIGINT) or a part fails
// (the summary then carries "error" and the function rethrows).
#include <atomic>

#include <nlohmann/json_fwd.hpp>

#include "coopsim/agent/run_config.hpp"

namespace coopsim::agent {

// Returns the summary (also written to summary.json).
nlohmann::json run_embedded(const RunConfig& config, const std::atomic<bool>* stop = nullptr);

}  // namespace coopsim::agent
