#include "coopsim/common/bev_box.hpp"

#include "coopsim/common/bev_grid.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace coopsim {

std::vector<Vec2> bev_corners(const BevBox& b) {
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const double hl = 0.5 * b.length_m, hw = 0.5 * b.width_m;
  const double dx[4] = {hl, -hl, -hl, hl}, dy[4] = {hw, hw, -hw, -hw};
  // (hl,hw) -> (-hl,hw) -> (-hl,-hw) -> (hl,-hw) is counter-clockwise.
  std::vector<Vec2> out(4);
  for (int i = 0; i < 4; ++i)
    out[i] = {b.x_m + c * dx[i] - s * dy[i], b.y_m + s * dx[i] + c * dy[i]};
  return out;
}

double polygon_area(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    a += p[j].x * p[i].y - p[i].x * p[j].y;
  return 0.5 * a;
}

namespace {

double cross(Vec2 o, Vec2 a, Vec2 b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

}  // namespace

double convex_intersection_area(const std::vector<Vec2>& subject, const std::vector<Vec2>& clip) {
  std::vector<Vec2> out = subject, in;
  for (size_t i = 0; i < clip.size() && !out.empty(); ++i) {
    const Vec2 a = clip[i], b = clip[(i + 1) % clip.size()];
    in.swap(out);
    out.clear();
    for (size_t k = 0; k < in.size(); ++k) {
      const Vec2 p = in[k], q = in[(k + 1) % in.size()];
      const double dp = cross(a, b, p), dq = cross(a, b, q);
      const bool p_in = dp >= 0.0, q_in = dq >= 0.0;
      if (p_in) out.push_back(p);
      if (p_in != q_in) {
        const double t = dp / (dp - dq);
        out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
      }
    }
  }
  return out.size() < 3 ? 0.0 : std::abs(polygon_area(out));
}

double bev_iou(const BevBox& a, const BevBox& b) {
  // Cheap reject on the circumscribed circles before clipping.
  const double ra = 0.5 * std::hypot(a.length_m, a.width_m);
  const double rb = 0.5 * std::hypot(b.length_m, b.width_m);
  if (std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) > ra + rb) return 0.0;
  const double inter = convex_intersection_area(bev_corners(a), bev_corners(b));
  const double uni = a.length_m * a.width_m + b.length_m * b.width_m - inter;
  return uni > 0.0 ? inter / uni : 0.0;
}

std::vector<int> rotated_nms(const std::vector<BevBox>& boxes, double iou_threshold) {
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int i, int j) { return boxes[i].score > boxes[j].score; });
  std::vector<int> keep;
  for (int i : order) {
    bool suppressed = false;
    for (int k : keep) {
      if (bev_iou(boxes[i], boxes[k]) > iou_threshold) {
        suppressed = true;
        break;
      }
    }
    if (!suppressed) keep.push_back(i);
  }
  return keep;
}

BevBox to_sensor_box(const VehicleBox& v, const Pose& sensor) {
  const Vec2 c = world_to_ego(sensor, v.pose.x_m, v.pose.y_m);
  BevBox b;
  b.x_m = c.x;
  b.y_m = c.y;
  b.z_m = v.pose.z_m + 0.5 * v.height_m - sensor.z_m;
  b.length_m = v.length_m;
  b.width_m = v.width_m;
  b.height_m = v.height_m;
  b.yaw_rad = wrap_angle_rad(v.pose.yaw_rad - sensor.yaw_rad);
  return b;
}

}  // namespace coopsim
