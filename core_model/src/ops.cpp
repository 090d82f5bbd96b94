#include "ops.hpp"

#include <ATen/CPUGeneratorImpl.h>

#include <algorithm>
#include <cmath>

#include "coopsim/common/error.hpp"

namespace coopsim::core_model {

namespace F = torch::nn::functional;

torch::Tensor to_tensor(const BevImage& img) {
  return torch::from_blob(const_cast<float*>(img.data.data()),
                          {1, img.channels, img.rows, img.cols}, torch::kFloat32)
      .clone();
}

torch::Tensor valid_cells(const torch::Tensor& bev, int stride) {
  // The density channel is last (bev.hpp); > 0 exactly when a point fell in the cell.
  const torch::Tensor occupied = (bev.narrow(1, bev.size(1) - 1, 1) > 0).to(torch::kFloat32);
  return stride == 1 ? occupied : F::max_pool2d(occupied, F::MaxPool2dFuncOptions(stride));
}

torch::Tensor select_cells(const torch::Tensor& message, const CompressionConfig& c,
                           std::optional<std::uint64_t> seed, const torch::Tensor& valid) {
  torch::Tensor act = message.abs().sum(0).flatten();
  int64_t n = act.numel();
  torch::Tensor candidates;  // undefined: every cell of the grid
  if (valid.defined()) {
    candidates = (valid.flatten() > 0.5).nonzero().flatten();
    n = candidates.numel();
    act = act.index_select(0, candidates);
  }
  if (n == 0) return torch::zeros({0}, torch::kLong);
  const int64_t k = std::clamp<int64_t>(std::llround(c.top_k * n), 1, n);
  const int64_t m = std::clamp<int64_t>(std::llround(c.uniform * k), 1, k);
  torch::Tensor top = k == n ? torch::arange(n, torch::kLong) : std::get<1>(act.topk(k));
  if (m < k) {
    c10::optional<at::Generator> gen;
    if (seed) gen = at::make_generator<at::CPUGeneratorImpl>(*seed);
    top = top.index_select(0, torch::randperm(k, gen, torch::kLong).narrow(0, 0, m));
  }
  if (candidates.defined()) top = candidates.index_select(0, top);
  return std::get<0>(top.sort());
}

torch::Tensor selection_mask(const torch::Tensor& messages, const CompressionConfig& c,
                             const torch::Tensor& valid) {
  const int64_t J = messages.size(0), h = messages.size(2), w = messages.size(3);
  torch::Tensor mask = torch::zeros({J, h * w});
  for (int64_t j = 0; j < J; ++j) {
    const torch::Tensor cells =
        select_cells(messages[j].detach(), c, std::nullopt, valid.defined() ? valid[j] : valid);
    mask[j].index_fill_(0, cells, 1.0);
  }
  return mask.view({J, 1, h, w});
}

torch::Tensor confidence_mask(const torch::Tensor& confidence, double threshold,
                              const torch::Tensor& valid) {
  torch::Tensor keep = (confidence >= threshold).to(torch::kFloat32);
  if (valid.defined()) keep = keep * (valid > 0.5).to(torch::kFloat32);
  return keep;
}

torch::Tensor confidence_cells(const torch::Tensor& confidence, double threshold,
                               const torch::Tensor& valid) {
  return (confidence_mask(confidence, threshold, valid).flatten() > 0.5).nonzero().flatten();
}

torch::Tensor warp_theta(const Rigid2& r, const BevGrid& g) {
  // ego metres x = cx + hx u (u in [-1, 1]); partner p = R x + t; u' = (p - c) / h.
  const double cx = 0.5 * (g.x_min_m + g.x_max_m), cy = 0.5 * (g.y_min_m + g.y_max_m);
  const double hx = 0.5 * (g.x_max_m - g.x_min_m), hy = 0.5 * (g.y_max_m - g.y_min_m);
  const double r00 = r.c, r01 = -r.s, r10 = r.s, r11 = r.c;
  const float theta[6] = {static_cast<float>(r00),
                          static_cast<float>(r01 * hy / hx),
                          static_cast<float>((r00 * cx + r01 * cy + r.tx - cx) / hx),
                          static_cast<float>(r10 * hx / hy),
                          static_cast<float>(r11),
                          static_cast<float>((r10 * cx + r11 * cy + r.ty - cy) / hy)};
  return torch::from_blob(const_cast<float*>(theta), {2, 3}, torch::kFloat32).clone();
}

torch::Tensor warp_features(const torch::Tensor& feats, const std::vector<Rigid2>& ego_to_partner,
                            const BevGrid& grid) {
  const int64_t J = feats.size(0);
  if (static_cast<int64_t>(ego_to_partner.size()) != J)
    throw Error("warp_features", "one relative pose per partner feature map needed");
  if (J == 0) return feats;
  std::vector<torch::Tensor> thetas;
  for (const Rigid2& r : ego_to_partner) thetas.push_back(warp_theta(r, grid));
  const torch::Tensor sampling = F::affine_grid(torch::stack(thetas), feats.sizes(), false);
  return F::grid_sample(feats, sampling,
                        F::GridSampleFuncOptions()
                            .mode(torch::kBilinear)
                            .padding_mode(torch::kZeros)
                            .align_corners(false));
}

torch::Tensor resample(const torch::Tensor& maps, const BevGrid& src, const BevGrid& dst) {
  // dst normalized u -> metres -> src normalized: u_s = (dcx + dhx u - scx) / shx.
  const double scx = 0.5 * (src.x_min_m + src.x_max_m), scy = 0.5 * (src.y_min_m + src.y_max_m);
  const double shx = 0.5 * (src.x_max_m - src.x_min_m), shy = 0.5 * (src.y_max_m - src.y_min_m);
  const double dcx = 0.5 * (dst.x_min_m + dst.x_max_m), dcy = 0.5 * (dst.y_min_m + dst.y_max_m);
  const double dhx = 0.5 * (dst.x_max_m - dst.x_min_m), dhy = 0.5 * (dst.y_max_m - dst.y_min_m);
  const float theta[6] = {
      static_cast<float>(dhx / shx),         0.0f,
      static_cast<float>((dcx - scx) / shx), 0.0f,
      static_cast<float>(dhy / shy),         static_cast<float>((dcy - scy) / shy)};
  const torch::Tensor t = torch::from_blob(const_cast<float*>(theta), {1, 2, 3}, torch::kFloat32)
                              .expand({maps.size(0), 2, 3});
  const torch::Tensor sampling =
      F::affine_grid(t.contiguous(), {maps.size(0), maps.size(1), dst.rows(), dst.cols()}, false);
  return F::grid_sample(maps, sampling,
                        F::GridSampleFuncOptions()
                            .mode(torch::kBilinear)
                            .padding_mode(torch::kZeros)
                            .align_corners(false));
}

}  // namespace coopsim::core_model
