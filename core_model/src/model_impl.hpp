#pragma once
// CoreModel's private state (torch), shared by model.cpp, checkpoint.cpp, the
// trainer and the white-box tests.
#include <torch/torch.h>

#include "coopsim/core_model/anchors.hpp"
#include "coopsim/core_model/model.hpp"
#include "network.hpp"

namespace coopsim::core_model {

struct EncodedFrame {
  torch::Tensor features;  // [1,C,h,w]
  Pose pose;
};

// Outputs of one forward pass for one ego.
struct Heads {
  torch::Tensor cls, reg, seg, recon;  // recon undefined unless method core
};

struct CoreModel::Impl {
  explicit Impl(const CoreConfig& c);
  // Receiver side for dense (training) or scattered (inference) message grids
  // [J,C',h',w'] in partner frames and their {0,1} masks of sent cells [J,1,h',w'] ->
  // warped, decompressed ego-frame features [J,C,h,w] times the warped mask, and that
  // mask (`valid`, [J,1,h,w] in [0,1]): unsent and out-of-view cells are exactly 0,
  // not the decompressor's relu(BN(0)).
  struct Received {
    torch::Tensor features, valid;  // undefined when J = 0
  };
  Received receive(const torch::Tensor& message_grids, const torch::Tensor& sent_masks,
                   const std::vector<Rigid2>& ego_to_partner);
  Heads heads(const torch::Tensor& fused, bool with_recon);
  // Inference: ego features [1,C,h,w] at ego_pose and the partners' messages -> fused
  // features (fuse()'s decompress, warp and fusion stages; their ms into timings).
  torch::Tensor fuse_partners(const torch::Tensor& ego_features, const Pose& ego_pose,
                              const std::vector<SparseMessage>& partners,
                              StageTimings* timings = nullptr);
  BevGrid feature_grid() const;  // extent of the BEV grid, cells of feature stride
  BevGrid message_grid() const;  // ... cells of feature x compressor stride

  CoreConfig config;
  // fuse() with receive() + CoreNet::fuse on dense maps instead of the sparse path
  // (sparse_fusion.hpp); the same function, kept selectable to compare the two.
  bool dense_fusion = false;
  CoreNet net{nullptr};
  AnchorGrid anchors;
};

}  // namespace coopsim::core_model
