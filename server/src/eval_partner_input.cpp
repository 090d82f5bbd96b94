#include "eval_partner_input.hpp"

#include <random>

#include "coopsim/common/error.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/common/stable_hash.hpp"
#include "coopsim/dataset/layout.hpp"

namespace coopsim::server {

std::vector<int> apply_latency(EvalFrame& f, const dataset::DatasetReader& reader,
                               const std::set<int>& scenario_frames, int latency_steps, bool clouds,
                               std::size_t& unheard) {
  std::vector<int> from;
  if (latency_steps <= 0) {
    for (std::size_t k = 0; k < f.others.size(); ++k) from.push_back(f.frame);
    return from;
  }
  const int delayed = f.frame - latency_steps;
  if (!f.others.empty() && scenario_frames.count(delayed) == 0) {
    throw Error(dataset::frame_file(reader.root(), f.split, f.scenario, f.others.front().cav_id,
                                    delayed, ".yaml"),
                "--latency-steps " + std::to_string(latency_steps) + " needs frame " +
                    dataset::frame_stem(delayed) + " for the frame " +
                    dataset::frame_stem(f.frame) +
                    ", and no CAV of the scenario has it: make the dataset with "
                    "`gen-data --every 1`");
  }
  std::vector<dataset::FrameRecord> heard;
  for (const auto& r : f.others) {
    if (!dataset::is_frame_complete(reader.root(), f.split, f.scenario, r.cav_id, delayed)) {
      ++unheard;
      continue;
    }
    heard.push_back(reader.load_frame(f.split, f.scenario, r.cav_id, delayed, clouds));
    from.push_back(delayed);
  }
  f.others = std::move(heard);
  return from;
}

void apply_pose_noise(EvalFrame& f, const PartnerPerturbation& p) {
  if (p.pose_noise_m == 0.0 && p.pose_noise_deg == 0.0) return;
  for (auto& r : f.others) {
    std::uint64_t h = kFnv1aOffset;  // fixed-definition hash: the draws never change
    h = fnv1a(h, &p.noise_seed, sizeof p.noise_seed);
    h = fnv1a(h, f.scenario.data(), f.scenario.size());
    const std::int64_t frame = f.frame;  // the evaluated frame, also under latency
    h = fnv1a(h, &frame, sizeof frame);
    h = fnv1a(h, &r.cav_id, sizeof r.cav_id);
    std::mt19937_64 rng(h);
    std::normal_distribution<double> n(0.0, 1.0);
    const double dx = n(rng), dy = n(rng), dyaw = n(rng);
    r.lidar_pose.x_m += p.pose_noise_m * dx;
    r.lidar_pose.y_m += p.pose_noise_m * dy;
    r.lidar_pose.yaw_rad =
        wrap_angle_rad(r.lidar_pose.yaw_rad + deg_to_rad(p.pose_noise_deg) * dyaw);
  }
}

}  // namespace coopsim::server
