#pragma once
// Inference-only receiver and CORE collaboration computed on the cells that carry a
// partner's data (private: torch). Same function as CoreModel::Impl::receive followed by
// CollaborationImpl::forward (the dense, differentiable formulation the trainer uses and
// the tests compare against, max |diff| at float rounding): a partner cell whose warped
// mask is 0 is exactly 0 there and is weighed by 0, so only the cells of S_j = {valid_j >
// 0} (about a quarter of the grid in the main job) and their l x l neighbourhood matter.
// Measured before this path (main job, 3.2 partners): decompress+warp 10.3 ms and fuse
// 28.2 ms per agent-step, the largest stages of a step.
#include <torch/torch.h>

#include <vector>

#include "coopsim/core_model/bev.hpp"
#include "network.hpp"

namespace coopsim::core_model {

// One partner's data in the ego frame on its cells S_j: cells [n] int64 (row-major index
// of the feature grid, ascending), valid [n] in (0,1], features [n,C] (cell-major, already
// times valid), equal to receive()'s features and valid at those cells.
struct SparsePartner {
  torch::Tensor cells, valid, features;
};
struct SparseReceived {
  std::vector<SparsePartner> partners;
  torch::Tensor valid;  // [J,1,H,W], receive()'s mask, bit for bit
  int64_t H = 0, W = 0;
};

// True when receive_sparse applies: eval mode and message grid = feature grid
// (compressor_stride 1; a coarser message grid takes the dense path).
bool sparse_receive_applies(const CoreNetImpl& net, int compressor_stride);

// grids [J,h*w,C'] scattered message values, cell-major (a message's rows as sent),
// sent_masks [J,1,h,w] {0,1} in partner frames, ego_to_partner per partner, the message
// grid's extent.
SparseReceived receive_sparse(DecompressorImpl& decompressor, const torch::Tensor& grids,
                              const torch::Tensor& sent_masks,
                              const std::vector<Rigid2>& ego_to_partner, const BevGrid& grid);

// receive()'s dense features [J,C,H,W] from the sparse ones (zeros off S_j), for the
// fusion modules of the other methods.
torch::Tensor densify(const SparseReceived& r, int64_t channels);

// CollaborationImpl::forward(ego, densify(r), r.valid) for ego [1,C,H,W] -> [1,C,H,W].
torch::Tensor collaborate_sparse(CollaborationImpl& collab, const torch::Tensor& ego,
                                 const SparseReceived& r);

}  // namespace coopsim::core_model
