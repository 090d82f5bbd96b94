#include "coopsim/server/eval_gt_methods.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "coopsim/common/stable_hash.hpp"
#include "coopsim/dataset/bev_masks.hpp"

namespace coopsim::server {

MethodOutput GtMethod::infer(const EvalFrame& frame) {
  MethodOutput out;
  for (const auto& g : frame.gt) {
    BevBox b = g.box;
    b.score = 1.0;
    out.boxes.push_back(b);
  }
  out.has_masks = frame.has_gt_masks;
  if (out.has_masks) out.masks = frame.gt_masks;
  return out;
}

GtPerturbedMethod::GtPerturbedMethod(PerturbConfig c) : config_(c) {
  const std::string where = "gt-perturbed";
  if (!(c.drop_fraction >= 0.0 && c.drop_fraction <= 1.0))
    throw Error(where, "drop fraction outside [0, 1]");
  if (!(c.position_sigma_m >= 0.0) || !std::isfinite(c.position_sigma_m))
    throw Error(where, "position sigma must be >= 0");
  if (!(c.yaw_sigma_rad >= 0.0) || !std::isfinite(c.yaw_sigma_rad))
    throw Error(where, "yaw sigma must be >= 0");
  if (c.false_positives_per_frame < 0 || c.false_positives_per_frame > 1000)
    throw Error(where, "false positives per frame outside [0, 1000]");
}

std::string GtPerturbedMethod::settings_json() const {
  std::ostringstream s;
  s.precision(17);
  s << "{\"seed\": " << config_.seed << ", \"drop_fraction\": " << config_.drop_fraction
    << ", \"position_sigma_m\": " << config_.position_sigma_m
    << ", \"yaw_sigma_rad\": " << config_.yaw_sigma_rad
    << ", \"false_positives_per_frame\": " << config_.false_positives_per_frame << "}";
  return s.str();
}

MethodOutput GtPerturbedMethod::infer(const EvalFrame& frame) {
  const std::uint64_t scen = fnv1a(frame.scenario);
  std::seed_seq seq{static_cast<std::uint32_t>(config_.seed),
                    static_cast<std::uint32_t>(config_.seed >> 32),
                    static_cast<std::uint32_t>(scen), static_cast<std::uint32_t>(scen >> 32),
                    static_cast<std::uint32_t>(frame.frame)};
  std::mt19937_64 rng(seq);
  std::normal_distribution<double> unit_normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);

  std::vector<std::size_t> visible;
  for (std::size_t i = 0; i < frame.gt.size(); ++i)
    if (frame.gt[i].visible) visible.push_back(i);
  std::shuffle(visible.begin(), visible.end(), rng);
  const auto n_drop = static_cast<std::size_t>(std::lround(config_.drop_fraction * visible.size()));
  std::vector<bool> dropped(frame.gt.size(), false);
  for (std::size_t k = 0; k < n_drop; ++k) dropped[visible[k]] = true;

  MethodOutput out;
  for (std::size_t i = 0; i < frame.gt.size(); ++i) {
    if (dropped[i]) continue;
    BevBox b = frame.gt[i].box;
    b.x_m += config_.position_sigma_m * unit_normal(rng);
    b.y_m += config_.position_sigma_m * unit_normal(rng);
    b.yaw_rad = wrap_angle_rad(b.yaw_rad + config_.yaw_sigma_rad * unit_normal(rng));
    b.score = 0.5 + 0.5 * unit(rng);
    out.boxes.push_back(b);
  }
  // False positives inside the area: a disc samples radius by sqrt for uniform density.
  for (int k = 0; k < config_.false_positives_per_frame; ++k) {
    BevBox b;
    if (frame.area.radius_m > 0.0) {
      const double r = frame.area.radius_m * std::sqrt(unit(rng)), a = 2.0 * kPi * unit(rng);
      b.x_m = r * std::cos(a);
      b.y_m = r * std::sin(a);
    } else {
      b.x_m = frame.area.half_x_m * (2.0 * unit(rng) - 1.0);
      b.y_m = frame.area.half_y_m * (2.0 * unit(rng) - 1.0);
    }
    b.length_m = 4.5;
    b.width_m = 1.8;
    b.height_m = 1.5;
    b.yaw_rad = kPi * (2.0 * unit(rng) - 1.0);
    b.score = 0.5 * unit(rng);
    out.boxes.push_back(b);
  }
  if (frame.has_gt_masks) {
    out.has_masks = true;
    out.masks.road = frame.gt_masks.road;
    out.masks.lane = frame.gt_masks.lane;
    out.masks.vehicle = dataset::empty_mask(frame.mask_grid);
    dataset::fill_boxes(out.masks.vehicle, frame.mask_grid, out.boxes);
  }
  return out;
}

}  // namespace coopsim::server
