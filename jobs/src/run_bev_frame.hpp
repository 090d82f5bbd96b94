#pragma once
// The BEV picture of one agent's step built from what the scorer side of a run holds:
// the lidar clouds it cast for every CAV this step, the agent's perception message
// (boxes, the partners whose messages it used), the ground truth and the static map.
// The same in the embedded run and in `coopsim bridge --domain`, whose agents run
// elsewhere: nothing here needs the agent's in-process result.
#include <map>
#include <string>
#include <vector>

#include "coopsim/agent/agent_runtime.hpp"
#include "coopsim/comm/messages.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/jobs/bev_picture.hpp"
#include "coopsim/sim_bridge/static_world.hpp"

namespace coopsim::jobs {

struct BevFrameSource {
  const std::map<std::string, size_t>* slot = nullptr;  // CAV id -> index below
  const std::vector<PointCloud>* clouds = nullptr;      // each CAV's cloud (sensor frame)
  const std::vector<Pose>* sensor_poses = nullptr;      // each CAV's sensor pose
  const sim_bridge::StaticWorld* world = nullptr;       // road/lane underlay; null: none
};

// The picture covers the model's BEV range (ctx.model.bev.grid) at 10 px/m, draws
// ctx's communication range and names ctx's method; step_s turns the step into sim time.
// Partners' clouds are this step's (with latency > 0 the agent fused an older capture;
// the picture still shows where that partner's lidar reaches).
BevPicture bev_picture_of(const comm::PerceptionMsg& pm, const BevFrameSource& src,
                          const agent::AgentContext& ctx, double step_s,
                          std::vector<server::GtBox> gt);

}  // namespace coopsim::jobs
