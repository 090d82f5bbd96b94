#pragma once
// Distillation from early fusion (DiscoNet, Li et al. 2021), private: torch.
//
// The teacher is an `early` CoreModel loaded from a checkpoint, frozen and in eval
// mode. Its encoder features on the holistic cloud of a sample (the ego's and every
// partner's points in the ego frame: what early fusion sees) are the target of the
// student's fused feature map on the same [C,h,w] feature grid:
//   L_KD = mean over cells and channels of (fused - teacher)^2,
// or, occupied_only, the mean over the cells where the holistic input has a point
// (the empty rest of the grid is trivially matched and would dilute the term).
#include <memory>
#include <string>

#include "coopsim/core_model/sample.hpp"
#include "model_impl.hpp"

namespace coopsim::core_model {

struct DistillTarget {
  torch::Tensor features;  // [1,C,h,w], no grad
  torch::Tensor weight;    // [1,1,h,w] {0,1}, undefined unless occupied_only
};

class Distiller {
 public:
  // Loads the teacher for a student of `student`'s grid and encoder. Throws Error when
  // the file is not an `early` checkpoint or its shapes do not fit.
  Distiller(const CoreConfig& student, const std::string& teacher_path, bool occupied_only);
  DistillTarget target(const TrainingSample& s) const;

 private:
  std::unique_ptr<CoreModel> teacher_;
  bool occupied_only_;
};

// The term for one sample: 0 when student == teacher features; gradients flow into
// `student` only.
torch::Tensor distill_loss(const torch::Tensor& student, const DistillTarget& target);

}  // namespace coopsim::core_model
