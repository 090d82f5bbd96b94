#pragma once
// The typed content of one OPV2V frame of one CAV (`<frame:06d>.yaml` + `.pcd`), in
// coopsim's frames (see dataset/FRAMES.md for every difference from OPV2V/CARLA):
// world right-handed (x east, y north, z up), yaw counter-clockwise, SI units in memory
// (m, rad, m/s); the files hold degrees and km/h as OPV2V does.
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/bev_grid.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/point_cloud.hpp"

namespace coopsim::dataset {

// A ground-truth vehicle as one CAV's yaml records it (`vehicles: {id: {...}}`).
struct ObjectRecord {
  std::int64_t id = 0;  // OPV2V integer id (a CAV's id is its folder name)
  std::string sumo_id;  // coopsim extra: the SUMO vehicle id
  VehicleBox box;       // world frame; pose at the ground under the box centre
  double speed_mps = 0.0;
  // coopsim extra: lidar points of any CAV that hit it; -1 = unknown (a yaml without
  // the key, e.g. real OPV2V data), which counts as visible.
  std::int64_t visible_points = 0;
  bool visible() const { return visible_points != 0; }
};

struct FrameRecord {
  std::int64_t cav_id = 0;     // the CAV folder name
  std::string cav_sumo_id;     // coopsim extra
  int frame = 0;               // file stem, %06d
  double time_s = 0.0;         // coopsim extra: simulation time
  Pose lidar_pose;             // world frame, the lidar mount (`lidar_pose`)
  Pose ego_pose;               // world frame, the CAV's box centre on the ground (`true_ego_pos`)
  double ego_speed_mps = 0.0;  // `ego_speed` (km/h in the file)
  std::vector<ObjectRecord> objects;  // every other vehicle (not the CAV itself), as OPV2V
  PointCloud cloud;                   // sensor frame of lidar_pose
};

// Per-CAV BEV masks (`_road.png`, `_lane.png`, `_vehicle.png`): single-channel, 0 or 255,
// on the scenario's mask grid in the CAV's lidar frame, PNG orientation of bev_grid.hpp.
// An empty Image (width 0) means "not written".
struct FrameMasks {
  Image road, lane, vehicle;
};

// An object as a BEV box in the frame of `ego` (2D yaw-only transform; z relative to
// the ego's z), score 1.
BevBox to_ego_box(const ObjectRecord& object, const Pose& ego);
std::vector<BevBox> objects_in_ego(const std::vector<ObjectRecord>& objects, const Pose& ego);

// Continuous PNG pixel coordinates of an ego-frame point on `grid` (x right, y down;
// pixel (i, j) covers [i, i+1) x [j, j+1)), matching bev_grid.hpp's PNG rule.
Vec2 ego_to_png_px(const BevGrid& grid, double x_m, double y_m);

}  // namespace coopsim::dataset
