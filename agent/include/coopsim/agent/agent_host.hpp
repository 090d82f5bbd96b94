#pragma once
// Hosts a set of CAV agents in one process for one world step: casts their lidars into
// one Embree scene (one parallel pass), builds each agent's input, then runs the
// publish phase and the collaborate phase, each parallel over the agents (TBB arena of
// `threads`). The embedded run hosts every CAV; `coopsim agent` hosts the ones it was
// given; the bridge of a distributed run only casts (for the visibility rule).
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <oneapi/tbb/task_arena.h>

#include "coopsim/agent/agent_runtime.hpp"
#include "coopsim/agent/run_world_glue.hpp"
#include "coopsim/agent/world_scene.hpp"
#include "coopsim/raycast/lidar_caster.hpp"
#include "coopsim/raycast/lidar_scene.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::agent {

struct HostStep {
  std::vector<const sim_bridge::VehicleState*> cavs;     // hosted CAVs present this step
  std::vector<PointCloud> clouds;                        // [cav]
  std::vector<AgentStepInput> inputs;                    // [cav]
  std::vector<AgentStepResult> results;                  // [cav]
  std::set<std::string> visible;                         // vehicles any cloud hit
  std::vector<std::vector<std::string>> visible_by_cav;  // [cav] vehicles its cloud hit
  double raycast_ms = 0.0;
};

class AgentHost {
 public:
  AgentHost(const sim_bridge::StaticWorld& world, const raycast::LidarConfig& lidar,
            const AgentContext& ctx, comm::Participant& dds, int threads, double step_s);

  // Creates the agents (and their DDS endpoints) of `ids` now, before their CAVs
  // appear, so that other processes discover them before the first message.
  void prepare(const std::vector<std::string>& ids);

  // Lidars of `cavs` (CAVs of `w`), and the visibility set from their points.
  void cast(const sim_bridge::WorldState& w, HostStep& s);
  // cast() plus both agent phases for s.cavs; `all_cavs` are the step's known senders.
  void run(const sim_bridge::WorldState& w, const std::set<std::string>& all_cavs, HostStep& s);

  // Every agent's flush() within `timeout` in all; false if some acks did not come.
  bool flush(std::chrono::milliseconds timeout);

  const raycast::LidarConfig& lidar() const { return lidar_; }
  std::uint32_t agents_created() const { return next_index_; }

 private:
  const AgentContext& ctx_;
  comm::Participant& dds_;
  raycast::LidarConfig lidar_;
  raycast::LidarScene scene_;
  raycast::LidarCaster caster_;
  InstanceIds ids_;
  SpeedLimits limits_;
  tbb::task_arena arena_;
  double step_s_;
  std::map<std::string, std::unique_ptr<CavAgent>> agents_;
  std::set<std::string> seen_;  // CAVs that were present at least once
  std::uint32_t next_index_ = 0;
};

// coopsim_world back into a WorldState (boxes, speeds, CAV flags; no lane ids).
sim_bridge::WorldState from_world_msg(const comm::WorldMsg& m);

}  // namespace coopsim::agent
