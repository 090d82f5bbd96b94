#include "coopsim/core_model/bev.hpp"

#include <cmath>
#include <cstdint>

#include "coopsim/common/error.hpp"

namespace coopsim::core_model {

BevImage voxelize(const PointCloud& cloud, const BevConfig& config) {
  const BevGrid& g = config.grid;
  BevImage img;
  img.channels = config.channels();
  img.rows = g.rows();
  img.cols = g.cols();
  const size_t plane = static_cast<size_t>(img.rows) * img.cols;
  img.data.assign(plane * img.channels, 0.0f);
  if (cloud.y.size() != cloud.x.size() || cloud.z.size() != cloud.x.size())
    throw Error("voxelize", "point cloud x/y/z lengths differ");

  // Counts in an integer plane first, so the density is one log per occupied cell.
  std::vector<std::uint32_t> count(plane, 0);
  const float inv_cell = static_cast<float>(1.0 / g.cell_m);
  const float x0 = static_cast<float>(g.x_min_m), y0 = static_cast<float>(g.y_min_m);
  const float z0 = static_cast<float>(config.z_min_m), z1 = static_cast<float>(config.z_max_m);
  const float inv_dz = static_cast<float>(config.height_bins / (config.z_max_m - config.z_min_m));
  const int rows = img.rows, cols = img.cols, bins = config.height_bins;
  const size_t n = cloud.size();
  for (size_t i = 0; i < n; ++i) {
    const float z = cloud.z[i];
    if (!(z >= z0 && z < z1)) continue;  // also drops NaN
    const float fc = (cloud.x[i] - x0) * inv_cell, fr = (cloud.y[i] - y0) * inv_cell;
    if (!(fc >= 0.0f && fr >= 0.0f)) continue;
    const int col = static_cast<int>(fc), row = static_cast<int>(fr);
    if (col >= cols || row >= rows) continue;
    int bin = static_cast<int>((z - z0) * inv_dz);
    if (bin >= bins) bin = bins - 1;  // float rounding just below z_max
    const size_t cell = static_cast<size_t>(row) * cols + col;
    img.data[bin * plane + cell] = 1.0f;
    ++count[cell];
  }
  float* density = img.data.data() + bins * plane;
  const double inv_log_norm = 1.0 / std::log(config.density_norm_count);
  for (size_t c = 0; c < plane; ++c) {
    if (count[c] == 0) continue;
    density[c] = static_cast<float>(std::fmin(1.0, std::log1p(count[c]) * inv_log_norm));
  }
  return img;
}

Rigid2 relative_pose(const Pose& from, const Pose& to) {
  // p_to = R(-yaw_to) (R(yaw_from) p + t_from - t_to)
  Rigid2 r;
  const double dyaw = from.yaw_rad - to.yaw_rad;
  r.c = std::cos(dyaw);
  r.s = std::sin(dyaw);
  const double ct = std::cos(to.yaw_rad), st = std::sin(to.yaw_rad);
  const double dx = from.x_m - to.x_m, dy = from.y_m - to.y_m;
  r.tx = ct * dx + st * dy;
  r.ty = -st * dx + ct * dy;
  return r;
}

PointCloud transform_cloud(const PointCloud& cloud, const Pose& from, const Pose& to) {
  const Rigid2 r = relative_pose(from, to);
  const double c = r.c, s = r.s, tx = r.tx, ty = r.ty, tz = from.z_m - to.z_m;
  PointCloud out = cloud;
  for (size_t i = 0; i < cloud.size(); ++i) {
    const double x = cloud.x[i], y = cloud.y[i];
    out.x[i] = static_cast<float>(c * x - s * y + tx);
    out.y[i] = static_cast<float>(s * x + c * y + ty);
    out.z[i] = static_cast<float>(cloud.z[i] + tz);
  }
  return out;
}

PointCloud merge_clouds(const PointCloud& ego, const Pose& ego_pose,
                        const std::vector<PosedCloud>& partners) {
  PointCloud all = ego;
  for (const PosedCloud& p : partners) {
    if (!p.cloud) throw Error("merge_clouds", "partner cloud is null");
    const PointCloud t = transform_cloud(*p.cloud, p.pose, ego_pose);
    auto append = [](auto& dst, const auto& src) { dst.insert(dst.end(), src.begin(), src.end()); };
    append(all.x, t.x);
    append(all.y, t.y);
    append(all.z, t.z);
    append(all.intensity, t.intensity);
    append(all.label, t.label);
    append(all.instance, t.instance);
    append(all.ring, t.ring);
  }
  return all;
}

BevImage holistic_bev(const PointCloud& ego, const Pose& ego_pose,
                      const std::vector<PosedCloud>& partners, const BevConfig& config) {
  return voxelize(merge_clouds(ego, ego_pose, partners), config);
}

}  // namespace coopsim::core_model
