#pragma once
// The trainer's optimizer and learning-rate schedule (private: torch).
//
// AdamW over up to four parameter groups: {warm, new} x {decayed, not decayed}. Warm
// parameters are those an init_from copied (the pre-trained encoder and heads): they
// learn at warm_lr_scale x lr, the new fusion modules at lr. Weight decay applies to
// conv / linear weights only, not to BN weights or any bias (1-D tensors): decaying a
// BN scale or a bias towards 0 regularizes nothing and shifts the activations.
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "model_impl.hpp"

namespace coopsim::core_model {

// lr multiplier of 0-based step `step` of `total_steps`: linear warm-up to 1 over
// warmup_steps, then a cosine from 1 to min_lr_ratio at the last step. A function of
// the step only, so a resumed run takes the same lr at the same step.
double schedule_factor(const TrainConfig& config, std::int64_t step, std::int64_t total_steps);

class TrainOptimizer {
 public:
  TrainOptimizer(CoreNet& net, const std::set<std::string>& warm_parameters,
                 const TrainConfig& config);
  // Sets every group's lr for `step`, then zero_grad / backward is the caller's; step().
  double set_step(std::int64_t step, std::int64_t total_steps);  // returns the full lr
  void zero_grad() { adamw_->zero_grad(); }
  void step() { adamw_->step(); }
  void save(const std::string& path);
  void load(const std::string& path);  // throws Error when missing or unreadable
  std::size_t warm_count() const { return warm_count_; }
  const torch::optim::AdamW& adamw() const { return *adamw_; }

 private:
  std::unique_ptr<torch::optim::AdamW> adamw_;
  std::vector<double> scales_, decays_;  // per group: lr multiplier, weight decay
  TrainConfig config_;
  std::size_t warm_count_ = 0;
};

}  // namespace coopsim::core_model
