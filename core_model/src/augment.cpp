#include "augment.hpp"

#include <cmath>
#include <random>
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/common/stable_hash.hpp"
#include "coopsim/core_model/bev.hpp"

namespace coopsim::core_model {

namespace {

// A as a 2x2 matrix [[a, b], [c, d]] (scale included) and its inverse.
struct Linear2 {
  double a, b, c, d;
  Vec2 operator()(double x, double y) const { return {a * x + b * y, c * x + d * y}; }
};

Linear2 forward_map(const Similarity2& t) {
  const double co = std::cos(t.yaw_rad) * t.scale, si = std::sin(t.yaw_rad) * t.scale;
  const double f = t.flip ? -1.0 : 1.0;  // F = diag(1, f) is applied first: column 2 x f
  return {co, -si * f, si, co * f};
}

Linear2 inverse_map(const Similarity2& t) {
  // (s R F)^-1 = F R^T / s (F is its own inverse): row 2 of R^T / s times f.
  const double co = std::cos(t.yaw_rad) / t.scale, si = std::sin(t.yaw_rad) / t.scale;
  const double f = t.flip ? -1.0 : 1.0;
  return {co, si, -si * f, co * f};
}

bool inside(const BevGrid& g, double x, double y) {
  return x >= g.x_min_m && x < g.x_max_m && y >= g.y_min_m && y < g.y_max_m;
}

// Maps `cloud` (in its agent's own frame) by A, keeping the points whose ego-frame
// position (rel applied) lies inside the grid.
PointCloud map_cloud(const PointCloud& cloud, const Rigid2& rel, const Linear2& A, double scale,
                     const BevGrid& grid) {
  PointCloud out;
  out.reserve(cloud.size());
  for (size_t i = 0; i < cloud.size(); ++i) {
    const double x = cloud.x[i], y = cloud.y[i];
    if (!inside(grid, rel.c * x - rel.s * y + rel.tx, rel.s * x + rel.c * y + rel.ty)) continue;
    const Vec2 p = A(x, y);
    out.push_back(static_cast<float>(p.x), static_cast<float>(p.y),
                  static_cast<float>(cloud.z[i] * scale), cloud.intensity[i],
                  static_cast<SemanticLabel>(cloud.label[i]), cloud.instance[i], cloud.ring[i]);
  }
  return out;
}

}  // namespace

Similarity2 draw_augmentation(const TrainConfig& config, std::uint64_t epoch, std::uint64_t index) {
  Similarity2 t;
  if (!config.augment) return t;
  std::mt19937_64 rng(splitmix64(splitmix64(splitmix64(config.seed) ^ epoch) ^ index));
  const double r = deg_to_rad(config.aug_rotation_deg);
  t.flip = std::bernoulli_distribution(0.5)(rng);
  t.yaw_rad = std::uniform_real_distribution<double>(-r, r)(rng);
  t.scale = std::uniform_real_distribution<double>(config.aug_scale_min, config.aug_scale_max)(rng);
  return t;
}

void augment_sample(TrainingSample& s, const Similarity2& t, const BevGrid& grid) {
  if (t.identity()) return;
  if (!s.seg_labels.empty() &&
      s.seg_labels.size() != static_cast<size_t>(grid.rows()) * grid.cols())
    throw Error("augment_sample", "seg_labels size " + std::to_string(s.seg_labels.size()) +
                                      " does not match the BEV grid");
  const Linear2 A = forward_map(t), inv = inverse_map(t);
  const Pose& ego = s.ego_pose;
  s.ego_cloud = map_cloud(s.ego_cloud, Rigid2{}, A, t.scale, grid);
  for (size_t j = 0; j < s.partner_clouds.size() && j < s.partner_poses.size(); ++j) {
    Pose& pj = s.partner_poses[j];
    const Rigid2 to_ego = relative_pose(pj, ego);  // P_j: partner frame -> ego frame
    s.partner_clouds[j] = map_cloud(s.partner_clouds[j], to_ego, A, t.scale, grid);
    // A P_j A^-1: translation A t_j, rotation R F R(theta) F R^-1 = R(-theta) if flipped.
    const Vec2 tj = A(to_ego.tx, to_ego.ty);
    const double theta = std::atan2(to_ego.s, to_ego.c);
    const Vec2 w = ego_to_world(ego, tj.x, tj.y);
    pj.x_m = w.x;
    pj.y_m = w.y;
    pj.z_m = ego.z_m + t.scale * (pj.z_m - ego.z_m);
    pj.yaw_rad = wrap_angle_rad(ego.yaw_rad + (t.flip ? -theta : theta));
  }
  std::vector<BevBox> boxes;
  for (BevBox b : s.gt_boxes) {
    const Vec2 c = A(b.x_m, b.y_m);
    b.x_m = c.x, b.y_m = c.y, b.z_m *= t.scale;
    b.length_m *= t.scale, b.width_m *= t.scale, b.height_m *= t.scale;
    b.yaw_rad = wrap_angle_rad((t.flip ? -b.yaw_rad : b.yaw_rad) + t.yaw_rad);
    int row = 0, col = 0;
    if (grid.cell_of(b.x_m, b.y_m, row, col)) boxes.push_back(b);
  }
  s.gt_boxes = std::move(boxes);
  if (!s.seg_labels.empty()) {
    const int rows = grid.rows(), cols = grid.cols();
    std::vector<std::uint8_t> out(s.seg_labels.size(), kSegBackground);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) {
        const Vec2 p = grid.cell_centre(r, c), q = inv(p.x, p.y);
        int qr = 0, qc = 0;
        if (grid.cell_of(q.x, q.y, qr, qc))
          out[static_cast<size_t>(r) * cols + c] =
              s.seg_labels[static_cast<size_t>(qr) * cols + qc];
      }
    s.seg_labels = std::move(out);
  }
}

}  // namespace coopsim::core_model
