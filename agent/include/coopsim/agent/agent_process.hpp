#pragma once
// One `coopsim agent` process of a distributed run (see jobs/run.hpp for the bridge).
#include <atomic>

#include <nlohmann/json_fwd.hpp>

#include "coopsim/agent/run_config.hpp"

namespace coopsim::agent {

// `coopsim agent`: hosts config.hosted_cavs in this process on the DDS domain of a
// distributed run; follows coopsim_world (lockstep with the bridge's barrier) until
// config.steps worlds, config.idle_timeout_s without one, or `stop`. Writes the same
// perception.jsonl / connectivity.jsonl / timings.jsonl lines (its CAVs only) and a
// summary.json of the process.
nlohmann::json run_agent_process(const RunConfig& config, const std::atomic<bool>* stop = nullptr);

}  // namespace coopsim::agent
