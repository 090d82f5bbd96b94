#pragma once
// Everything a run derives from its RunConfig before the first step, identically in
// the embedded run, the distributed bridge and each `coopsim agent`: the manifest, the
// lidar (manifest block, then --lidar / --azimuth-steps), the connectivity (manifest
// block, then --comm-range / --loss / --latency / --budget / --budget-policy), the
// static world and the agents' shared context.
#include <cstdint>
#include <string>

#include "coopsim/agent/agent_runtime.hpp"
#include "coopsim/agent/run_config.hpp"
#include "coopsim/comm/participant.hpp"
#include "coopsim/raycast/lidar_config.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/seg_masks.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

namespace coopsim::agent {

struct RunSetup {
  sim_bridge::ScenarioManifest manifest;
  std::uint64_t seed = 0;
  raycast::LidarConfig lidar;
  sim_bridge::StaticWorld world;
  sim_bridge::SegConfig seg;  // the scorer's grid (the model's, 102.4 m): agents report on it
  AgentContext ctx;
};

// `agents_in_process`: how many CAVs this process runs in parallel (torch threads =
// threads / that, at least 1, so the cores are used once); -1: the CAVs the run
// expects (--cavs, else the manifest's selection). The manifest is read once, here.
RunSetup make_run_setup(const RunConfig& cfg, int agents_in_process = -1);

// The DDS participant settings of a run (domain id, discovery tag, interface and
// peers from the CLI; peers mean unicast discovery; the security identity by role, see
// RunConfig::dds_security: a secured agent process hosts one CAV, since a participant
// holds one identity and a CAV's may publish only as that CAV).
comm::ParticipantConfig participant_config(const RunConfig& cfg);

// A DDS discovery tag no other run on this host can match: host name, process id and
// the start time in nanoseconds. An embedded run with no --domain-tag gets one, so two
// runs on one machine (same domain, default 0) never see each other's samples.
std::string unique_run_tag();

}  // namespace coopsim::agent
