#pragma once
// One training forward pass: sample -> tensors -> network -> L = L_det + L_seg +
// lambda L_REC (private: torch).
#include <vector>

#include "coopsim/core_model/sample.hpp"
#include "model_impl.hpp"

namespace coopsim::core_model {

struct PreparedSample {
  torch::Tensor bev_ego;       // [1,C,H,W]
  torch::Tensor bev_partners;  // [J,C,H,W], J = 0 unless the method sends features
  std::vector<Rigid2> ego_to_partner;
  torch::Tensor holistic;    // [1,C,H,W], core only
  torch::Tensor seg_target;  // [1,H,W] long, undefined without labels
  torch::Tensor cls_target;  // [anchors] 1 / 0 / -1 (ignore)
  torch::Tensor reg_target;  // [anchors,7]
  int positives = 0;
};

PreparedSample prepare_sample(const CoreModel::Impl& m, const TrainingSample& s);

struct LossTerms {
  torch::Tensor total, cls, reg, seg, recon;  // scalars (seg/recon zero when absent)
  torch::Tensor fused;  // [1,C,h,w] fused ego features (the distillation student)
};

// Focal loss (sum over non-ignored anchors / max(1, positives)).
torch::Tensor focal_loss(const torch::Tensor& logits, const torch::Tensor& labels, double alpha,
                         double gamma, int positives);

LossTerms forward_loss(CoreModel::Impl& m, const PreparedSample& s, double recon_weight);

}  // namespace coopsim::core_model
