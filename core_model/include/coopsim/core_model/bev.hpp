#pragma once
// Points -> BEV input grid of the network (plain C++, one pass over the points).
//
// Channels [height_bins occupancies | density], layout [C][row = y][col = x] per the
// common BevGrid convention. Occupancy k is 1 when any point falls in the cell with
// z in [z_min + k dz, z_min + (k+1) dz); density = min(1, log(1+n)/log(norm)) with n
// the number of points of the cell inside the z range. Points outside the grid or
// the z range are ignored (a sensor sees beyond the grid; that is not an error).
#include <vector>

#include "coopsim/common/geometry.hpp"
#include "coopsim/common/point_cloud.hpp"
#include "coopsim/core_model/config.hpp"

namespace coopsim::core_model {

struct BevImage {
  int channels = 0, rows = 0, cols = 0;
  std::vector<float> data;  // [channels][rows][cols]
  float at(int c, int r, int col) const {
    return data[(static_cast<size_t>(c) * rows + r) * cols + col];
  }
};

BevImage voxelize(const PointCloud& cloud, const BevConfig& config);

// A partner's cloud (in its own sensor frame at `from`) expressed in the sensor frame of
// `to`: yaw-only rotation plus the full translation (pitch and roll are ignored).
PointCloud transform_cloud(const PointCloud& cloud, const Pose& from, const Pose& to);

struct PosedCloud {
  const PointCloud* cloud = nullptr;
  Pose pose;
};

// Union of the ego's and all partners' points in the ego frame (early fusion input).
PointCloud merge_clouds(const PointCloud& ego, const Pose& ego_pose,
                        const std::vector<PosedCloud>& partners);

// The holistic BEV: voxelization of that union (CORE's reconstruction target).
BevImage holistic_bev(const PointCloud& ego, const Pose& ego_pose,
                      const std::vector<PosedCloud>& partners, const BevConfig& config);

}  // namespace coopsim::core_model

namespace coopsim::core_model {

// The 2D rigid map from frame `from` to frame `to`: p_to = R p_from + t, R = [[c,-s],[s,c]].
struct Rigid2 {
  double c = 1, s = 0, tx = 0, ty = 0;
};
Rigid2 relative_pose(const Pose& from, const Pose& to);

}  // namespace coopsim::core_model
