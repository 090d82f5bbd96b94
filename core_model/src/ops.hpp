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

// Valid message cells of BEV inputs [N,C,H,W]: {0,1} [N,1,H/s,W/s], 1 where the
// agent's own lidar put at least one point (density channel > 0) in any of the s x s
// BEV cells a message cell covers (s = feature x compressor stride). A cell without
// points carries only the network's biases, never information: it is never sent.
torch::Tensor valid_cells(const torch::Tensor& bev, int stride);

// Cells of one message grid [C',h,w] to send, among the valid cells (`valid` [1,h,w]
// or [h,w] {0,1}; undefined: all cells): the top K of the n valid cells by
// channel-summed |activation|, K = round(top_k n), then a uniform R of those,
// round(uniform K). No valid cell: none sent. Sorted int64.
// `seed`: the uniform draw's own generator (inference: a pure function of the sender
// and the step, so agents running in parallel threads never share a random stream);
// unset: torch's global generator (training, seeded per epoch, one thread).
torch::Tensor select_cells(const torch::Tensor& message, const CompressionConfig& c,
                           std::optional<std::uint64_t> seed = std::nullopt,
                           const torch::Tensor& valid = {});
// Training: the same selection as a {0,1} mask [J,1,h,w] (scatter into zeros == mask);
// `valid` [J,1,h,w] as from valid_cells, undefined: all cells.
torch::Tensor selection_mask(const torch::Tensor& messages, const CompressionConfig& c,
                             const torch::Tensor& valid = {});

// where2comm: the valid cells whose confidence ([1,h,w] or [h,w] in [0,1]) is at least
// `threshold`, sorted int64 (inference); and the same as a {0,1} mask of [J,1,h,w]
// confidences and validities (training).
torch::Tensor confidence_cells(const torch::Tensor& confidence, double threshold,
                               const torch::Tensor& valid);
torch::Tensor confidence_mask(const torch::Tensor& confidence, double threshold,
                              const torch::Tensor& valid);

// affine_grid theta [2,3] that samples, for each cell of the ego grid, the matching
// point of the partner grid: ego_to_partner maps ego metres to partner metres. Both
// grids cover `grid`'s extent (any resolution: normalized coordinates).
torch::Tensor warp_theta(const Rigid2& ego_to_partner, const BevGrid& grid);
// affine_grid's float arithmetic leaks ~1e-7 of a sent neighbour into cells whose every
// sample is unsent (even an identity warp): below this a warped mask cell counts as
// unsent, so "no data" is exactly 0 and not 1e-7 x relu(BN(0)).
constexpr double kMaskFloor = 1e-3;
// feats [J,C,H,W] in partner frames -> ego frame (bilinear, zeros outside). A mask
// channel warped with the features (cat along C) gets the very same sampling.
torch::Tensor warp_features(const torch::Tensor& feats, const std::vector<Rigid2>& ego_to_partner,
                            const BevGrid& grid);

// Resamples maps on grid `src` ([N,K,H,W]) onto grid `dst` (same frame, any extent and
// resolution): bilinear, zeros outside `src`.
torch::Tensor resample(const torch::Tensor& maps, const BevGrid& src, const BevGrid& dst);

}  // namespace coopsim::core_model
