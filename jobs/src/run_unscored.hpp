#pragma once
// Why a run scored no CAV-step: its AP is undefined and `coopsim run` fails (exit 1)
// after writing summary.json, with this cause as the error (a run over a typo in the
// manifest's CAV ids must not pass as a run that detected nothing).
#include <cstddef>
#include <cstdint>
#include <string>

#include "coopsim/agent/run_config.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"

namespace coopsim::jobs {

// "" when at least one CAV-step was scored; else one line naming the cause: the
// manifest's CAV ids that never appeared, a CAV selection that chose none, or CAVs
// whose perception never reached the scorer.
std::string unscored_run_cause(const agent::RunConfig& cfg, const sim_bridge::ScenarioManifest& m,
                               std::uint32_t cavs_seen, std::size_t cav_steps_scored,
                               int steps_done);

}  // namespace coopsim::jobs
