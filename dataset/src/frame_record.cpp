#include "coopsim/dataset/frame_record.hpp"

namespace coopsim::dataset {

BevBox to_ego_box(const ObjectRecord& object, const Pose& ego) {
  const Vec2 c = world_to_ego(ego, object.box.pose.x_m, object.box.pose.y_m);
  BevBox b;
  b.x_m = c.x;
  b.y_m = c.y;
  // The record's pose is on the ground; a BevBox carries the box centre height.
  b.z_m = object.box.pose.z_m + 0.5 * object.box.height_m - ego.z_m;
  b.length_m = object.box.length_m;
  b.width_m = object.box.width_m;
  b.height_m = object.box.height_m;
  b.yaw_rad = wrap_angle_rad(object.box.pose.yaw_rad - ego.yaw_rad);
  b.score = 1.0;
  return b;
}

std::vector<BevBox> objects_in_ego(const std::vector<ObjectRecord>& objects, const Pose& ego) {
  std::vector<BevBox> out;
  out.reserve(objects.size());
  for (const auto& o : objects) out.push_back(to_ego_box(o, ego));
  return out;
}

Vec2 ego_to_png_px(const BevGrid& grid, double x_m, double y_m) {
  // col = (x - x_min) / cell; PNG row = rows - 1 - row, so continuous y runs downwards
  // from the top edge at y_max.
  return {(x_m - grid.x_min_m) / grid.cell_m, (grid.y_max_m - y_m) / grid.cell_m};
}

}  // namespace coopsim::dataset
