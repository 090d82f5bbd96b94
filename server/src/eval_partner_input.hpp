#pragma once
// What a method is handed about its partners under EvalConfig::perturbation: delayed
// records (latency) and noisy poses. Applied after the ego's scene, its GT and its
// partners bucket were made from the true current records, so the targets and the
// frame set per bucket stay those of the unperturbed evaluation.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/server/eval_method.hpp"
#include "coopsim/server/eval_runner.hpp"

namespace coopsim::server {

// Replaces each of f.others by its record of frame f.frame - latency_steps (cloud,
// pose, time); a partner without that frame is removed (not heard) and counted in
// `unheard`. `scenario_frames`: every frame any CAV of the scenario has, to tell "the
// partner's frame is missing" from "the dataset was not sampled every step" (an Error
// naming the frame). Returns the frame each remaining partner's input came from.
std::vector<int> apply_latency(EvalFrame& f, const dataset::DatasetReader& reader,
                               const std::set<int>& scenario_frames, int latency_steps, bool clouds,
                               std::size_t& unheard);

// Gaussian noise on every f.others[k].lidar_pose (x, y, yaw); nothing when both
// sigmas are 0. The draw depends on (noise_seed, f.scenario, f.frame, the partner's
// id) only.
void apply_pose_noise(EvalFrame& f, const PartnerPerturbation& p);

}  // namespace coopsim::server
