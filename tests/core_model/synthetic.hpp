#pragma once
// Synthetic lidar frames for the core_model tests: points sampled on the visible
// surfaces of vehicle boxes and on a ground plane, with the matching GT boxes and
// segmentation labels. Deterministic for a seed.
#include <random>
#include <vector>

#include "coopsim/core_model/bev.hpp"
#include "coopsim/core_model/config.hpp"
#include "coopsim/core_model/sample.hpp"

namespace coopsim::core_model::synth {

// A small grid that keeps tests fast: 25.6 m square, 0.4 m cells -> 64 x 64.
inline CoreConfig small_config(Method method) {
  CoreConfig c;
  c.method = method;
  c.bev.grid = BevGrid::square(25.6, 64);
  c.net.feature_channels = 16;
  c.net.message_channels = 8;
  c.net.seg_channels = 8;
  c.net.recon_channels = 8;
  c.net.compressor_stride = 2;  // the tests pin the strided message path (16 x 16)
  c.threads = 1;                // the suite runs beside other builds: no spinning second thread
  c.train.progress = false;
  return c;
}

// Box in the ego (sensor) frame, lidar 1.9 m above ground: ground at z = -1.9.
inline BevBox car(double x, double y, double yaw) {
  BevBox b;
  b.x_m = x, b.y_m = y, b.z_m = -1.9 + 0.78, b.length_m = 3.9, b.width_m = 1.6, b.height_m = 1.56;
  b.yaw_rad = yaw;
  return b;
}

// Ground plane over the grid (road where |y| < road_half_width) plus box surfaces.
inline PointCloud scene_cloud(const std::vector<BevBox>& boxes, std::uint64_t seed,
                              double extent_m = 25.6, int ground_points = 3000,
                              int box_points = 300) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  PointCloud pc;
  for (int i = 0; i < ground_points; ++i)
    pc.push_back(static_cast<float>(u(rng) * extent_m), static_cast<float>(u(rng) * extent_m),
                 -1.9f, 0.5f, SemanticLabel::kRoad, kNoInstance, 0);
  for (size_t k = 0; k < boxes.size(); ++k) {
    const BevBox& b = boxes[k];
    const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
    for (int i = 0; i < box_points; ++i) {
      // A point on the box surface: pick a face (top or one of four sides).
      double lx = u(rng) * b.length_m, ly = u(rng) * b.width_m, lz = u(rng) * b.height_m;
      switch (i % 5) {
        case 0:
          lz = 0.5 * b.height_m;
          break;
        case 1:
          lx = 0.5 * b.length_m;
          break;
        case 2:
          lx = -0.5 * b.length_m;
          break;
        case 3:
          ly = 0.5 * b.width_m;
          break;
        default:
          ly = -0.5 * b.width_m;
          break;
      }
      pc.push_back(static_cast<float>(b.x_m + c * lx - s * ly),
                   static_cast<float>(b.y_m + s * lx + c * ly), static_cast<float>(b.z_m + lz),
                   0.5f, SemanticLabel::kVehicle, static_cast<std::int32_t>(k), 0);
    }
  }
  return pc;
}

inline std::vector<std::uint8_t> scene_labels(const std::vector<BevBox>& boxes, const BevGrid& g,
                                              double road_half_width_m = 4.0) {
  std::vector<std::uint8_t> labels(static_cast<size_t>(g.rows()) * g.cols(), kSegBackground);
  for (int r = 0; r < g.rows(); ++r)
    for (int c = 0; c < g.cols(); ++c) {
      const Vec2 p = g.cell_centre(r, c);
      std::uint8_t l = std::abs(p.y) < road_half_width_m ? kSegRoad : kSegBackground;
      for (const BevBox& b : boxes) {
        const double dx = p.x - b.x_m, dy = p.y - b.y_m;
        const double lx = std::cos(b.yaw_rad) * dx + std::sin(b.yaw_rad) * dy;
        const double ly = -std::sin(b.yaw_rad) * dx + std::cos(b.yaw_rad) * dy;
        if (std::abs(lx) < 0.5 * b.length_m && std::abs(ly) < 0.5 * b.width_m) l = kSegVehicle;
      }
      labels[static_cast<size_t>(r) * g.cols() + c] = l;
    }
  return labels;
}

// One frame: ego at the origin, one partner 6 m ahead, boxes in the ego frame.
inline TrainingSample scene_sample(const std::vector<BevBox>& boxes, const BevGrid& g,
                                   std::uint64_t seed) {
  TrainingSample s;
  s.ego_cloud = scene_cloud(boxes, seed);
  s.gt_boxes = boxes;
  s.seg_labels = scene_labels(boxes, g);
  Pose partner;
  partner.x_m = 6.0;
  std::vector<BevBox> seen;  // the same world boxes in the partner frame
  for (BevBox b : boxes) {
    b.x_m -= 6.0;
    seen.push_back(b);
  }
  s.partner_clouds.push_back(scene_cloud(seen, seed + 1));
  s.partner_poses.push_back(partner);
  return s;
}

}  // namespace coopsim::core_model::synth
