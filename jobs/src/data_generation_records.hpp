#pragma once
// Private to the generator: one CAV's FrameRecord and masks from a step's world and
// its lidar frame, and the protocol/config descriptions of the run.
#include <string>

#include "coopsim/agent/lidar_frame.hpp"
#include "coopsim/dataset/frame_record.hpp"
#include "coopsim/dataset/protocol.hpp"
#include "coopsim/sim_bridge/seg_masks.hpp"

namespace coopsim::jobs {

// The record of sensor `k` of `frame` (cloud moved out of the frame). Objects: every
// other vehicle whose centre lies within gt_range_m of the CAV's centre.
dataset::FrameRecord make_frame_record(const sim_bridge::WorldState& world,
                                       agent::LidarFrame& frame, std::size_t k,
                                       agent::InstanceIds& ids, const raycast::LidarConfig& lidar,
                                       double gt_range_m);

// Road, lane and vehicle masks around the CAV's lidar pose; the vehicle mask holds the
// other vehicles (the CAV itself is not ground truth, as in its object list).
dataset::FrameMasks make_frame_masks(const sim_bridge::StaticWorld& static_world,
                                     const sim_bridge::WorldState& world, int cav_index,
                                     const Pose& lidar_pose, const sim_bridge::SegConfig& seg);

dataset::LidarProtocol lidar_protocol(const raycast::LidarConfig& lidar, double step_s);
// Every LidarConfig value as a JSON object text.
std::string lidar_config_json(const raycast::LidarConfig& lidar);

}  // namespace coopsim::jobs
