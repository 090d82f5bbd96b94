#pragma once
// `coopsim run` in one process: SUMO as a child, every CAV agent, the scorer; DDS
// (one shared participant) carries every message between them.
//
// Writes as it goes into config.out_dir: perception.jsonl, connectivity.jsonl and
// timings.jsonl (one line per agent and step, flushed per step), bev_<step>_<cav>.png,
// and summary.json at the end - also when `stop` becomes true (SIGINT) or a part fails
// (the summary then carries "error" and the function throws RunFailed). A run that
// scored no CAV-step (no CAVs, or the manifest's CAV ids never appeared) fails too:
// its AP is undefined, and the error names the cause.
#include <atomic>
#include <memory>

#include <nlohmann/json_fwd.hpp>

#include "coopsim/agent/run_config.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::jobs {

// A run that failed once started: summary.json is written and carries "error"; the
// exception carries that summary too (the CLI prints its summary line, then the error).
class RunFailed : public Error {
 public:
  RunFailed(std::string where, const std::string& what, const nlohmann::json& summary);
  const nlohmann::json& summary() const { return *summary_; }

 private:
  std::shared_ptr<const nlohmann::json> summary_;
};

// Returns the summary (also written to summary.json).
nlohmann::json run_embedded(const agent::RunConfig& config,
                            const std::atomic<bool>* stop = nullptr);

// `coopsim bridge --domain` (and its alias `coopsim run --external-agents`): the bridge
// and scorer of a distributed run. The same loop as run_embedded (one code path): SUMO
// as a child, coopsim_world published, the lockstep barrier on coopsim_ready (an agent
// not ready within ready_timeout_ms is reported in the summary, not waited for),
// coopsim_control applied to the CAVs (closed loop unless open_loop), and the scoring
// of the coopsim_perception received; the CAV agents run in `coopsim agent` processes.
// Waits for config.agent_processes agent processes (if > 0) before the first step.
// Writes the embedded run's files and summary; per-agent timings and link outcomes are
// the agents' to log (each `coopsim agent` writes its own timings/connectivity.jsonl).
nlohmann::json run_bridge(const agent::RunConfig& config, const std::atomic<bool>* stop = nullptr);

}  // namespace coopsim::jobs
