#include "train_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "checkpoint_guard.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/file_size_cap.hpp"

namespace coopsim::core_model {

double schedule_factor(const TrainConfig& c, std::int64_t step, std::int64_t total_steps) {
  if (step < c.warmup_steps) return static_cast<double>(step + 1) / c.warmup_steps;
  const std::int64_t decay_steps = std::max<std::int64_t>(1, total_steps - c.warmup_steps - 1);
  const double p = std::clamp(static_cast<double>(step - c.warmup_steps) / decay_steps, 0.0, 1.0);
  return c.min_lr_ratio + (1.0 - c.min_lr_ratio) * 0.5 * (1.0 + std::cos(kPi * p));
}

TrainOptimizer::TrainOptimizer(CoreNet& net, const std::set<std::string>& warm,
                               const TrainConfig& c)
    : config_(c) {
  // Fixed group order (warm decayed, warm not, new decayed, new not) and parameter order
  // (named_parameters), so a saved optimizer state maps back onto the same tensors.
  std::vector<torch::Tensor> buckets[4];
  for (const auto& p : net->named_parameters(true)) {
    const bool is_warm = warm.count(p.key()) > 0, decayed = p.value().dim() > 1;
    buckets[(is_warm ? 0 : 2) + (decayed ? 0 : 1)].push_back(p.value());
    warm_count_ += is_warm ? 1 : 0;
  }
  std::vector<torch::optim::OptimizerParamGroup> groups;
  for (int b = 0; b < 4; ++b) {
    if (buckets[b].empty()) continue;
    const double scale = b < 2 ? c.warm_lr_scale : 1.0, decay = b % 2 == 0 ? c.weight_decay : 0.0;
    auto options = std::make_unique<torch::optim::AdamWOptions>(c.learning_rate * scale);
    options->weight_decay(decay);
    groups.emplace_back(buckets[b], std::move(options));
    scales_.push_back(scale);
    decays_.push_back(decay);
  }
  adamw_ = std::make_unique<torch::optim::AdamW>(
      std::move(groups), torch::optim::AdamWOptions(c.learning_rate).weight_decay(c.weight_decay));
}

double TrainOptimizer::set_step(std::int64_t step, std::int64_t total_steps) {
  const double lr = config_.learning_rate * schedule_factor(config_, step, total_steps);
  auto& groups = adamw_->param_groups();
  for (size_t g = 0; g < groups.size(); ++g) {
    auto& o = static_cast<torch::optim::AdamWOptions&>(groups[g].options());
    o.lr(lr * scales_[g]);
    o.weight_decay(decays_[g]);  // the config's, also over a resumed state's
  }
  return lr;
}

void TrainOptimizer::save(const std::string& path) {
  try {
    torch::save(*adamw_, path);
  } catch (const c10::Error& e) {
    throw Error(path, std::string("cannot write optimizer state: ") + e.what_without_backtrace());
  }
}

void TrainOptimizer::load(const std::string& path) {
  if (!path_exists(path)) throw Error(path, "optimizer state for resume not found");
  check_file_size(path, std::uintmax_t(1) << 30, "optimizer state");
  check_checkpoint_container(path);  // written by torch::save like a checkpoint
  try {
    torch::load(*adamw_, path);
  } catch (const c10::Error& e) {
    throw Error(path, std::string("cannot read optimizer state: ") + e.what_without_backtrace());
  }
}

}  // namespace coopsim::core_model
