#pragma once
// The BEV picture of one agent's step built from what the scorer side of a run holds:
// the lidar clouds it cast for every CAV this step, the agent's perception message
// (boxes, segmentation RLE, the partners whose messages it used) and the ground truth.
// The same in the embedded run and in `coopsim bridge --domain`, whose agents run
// elsewhere: nothing here needs the agent's in-process result.
#include <map>
#include <string>
#include <vector>

#include "coopsim/comm/messages.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/jobs/bev_picture.hpp"

namespace coopsim::jobs {

struct BevFrameSource {
  const std::map<std::string, size_t>* slot = nullptr;  // CAV id -> index below
  const std::vector<PointCloud>* clouds = nullptr;      // each CAV's cloud (sensor frame)
  const std::vector<Pose>* sensor_poses = nullptr;      // each CAV's sensor pose
};

// Partners' clouds are this step's (with latency > 0 the agent fused an older capture;
// the picture still shows where that partner's lidar reaches).
BevPicture bev_picture_of(const comm::PerceptionMsg& pm, const BevFrameSource& src,
                          const BevGrid& grid, const BevGrid& seg_grid,
                          std::vector<server::GtBox> gt);

}  // namespace coopsim::jobs
