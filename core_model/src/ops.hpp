#pragma once
#include <cstdint>
#include <optional>
// Tensor operations between the plain-C++ API and the network (private: torch):
// BEV to tensor, the spatial top-K / uniform cell selection of f_COM, the pose warp
// and the mask-grid resample (both affine_grid + grid_sample).
#include <torch/torch.h>

#include <vector>

#include "coopsim/core_model/bev.hpp"
#include "coopsim/core_model/config.hpp"

namespace coopsim::core_model {

torch::Tensor to_tensor(const BevImage& img);  // [1,C,H,W] float (copy)

// Cells of one message grid [C',h,w] to send: the top K of h*w by channel-summed
// |activation|, then a uniform R of those (torch's global generator). Sorted int64.
// `seed`: the uniform draw's own generator (inference: a pure function of the sender
// and the step, so agents running in parallel threads never share a random stream);
// unset: torch's global generator (training, seeded per epoch, one thread).
torch::Tensor select_cells(const torch::Tensor& message, const CompressionConfig& c,
                           std::optional<std::uint64_t> seed = std::nullopt);
// Training: the same selection as a {0,1} mask [J,1,h,w] (scatter into zeros == mask).
torch::Tensor selection_mask(const torch::Tensor& messages, const CompressionConfig& c);

// affine_grid theta [2,3] that samples, for each cell of the ego grid, the matching
// point of the partner grid: ego_to_partner maps ego metres to partner metres. Both
// grids cover `grid`'s extent (any resolution: normalized coordinates).
torch::Tensor warp_theta(const Rigid2& ego_to_partner, const BevGrid& grid);
// feats [J,C,H,W] in partner frames -> ego frame (bilinear, zeros outside).
torch::Tensor warp_features(const torch::Tensor& feats, const std::vector<Rigid2>& ego_to_partner,
                            const BevGrid& grid);

// Resamples maps on grid `src` ([N,K,H,W]) onto grid `dst` (same frame, any extent and
// resolution): bilinear, zeros outside `src`.
torch::Tensor resample(const torch::Tensor& maps, const BevGrid& src, const BevGrid& dst);

}  // namespace coopsim::core_model
