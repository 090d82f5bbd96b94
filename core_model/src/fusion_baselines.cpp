#include "fusion_baselines.hpp"

#include <cmath>
#include <limits>

namespace coopsim::core_model {

namespace nn = torch::nn;
namespace F = torch::nn::functional;

namespace {

// Additive attention bias of the agents [ego, partners] at each cell, [1+J,1,H,W]: 0 for
// the ego, log(valid_j) for partner j (-inf where it has no data, so its softmax weight
// is exactly 0 and the ego keeps its own features there).
torch::Tensor presence_bias(const torch::Tensor& ego, const torch::Tensor& valid, int64_t J) {
  if (!valid.defined()) return torch::zeros({1 + J, 1, ego.size(2), ego.size(3)}, ego.options());
  const torch::Tensor zero = torch::zeros({1, 1, ego.size(2), ego.size(3)}, ego.options());
  const torch::Tensor log_valid =
      torch::log(valid).masked_fill(valid <= 0, -std::numeric_limits<float>::infinity());
  return torch::cat({zero, log_valid}, 0);
}

// 1-D Gaussian taps of 5 at sigma 1, normalized.
torch::Tensor gaussian_5x5() {
  std::vector<float> g(5);
  float sum = 0;
  for (int i = 0; i < 5; ++i) sum += g[i] = std::exp(-0.5f * static_cast<float>((i - 2) * (i - 2)));
  for (float& v : g) v /= sum;
  const torch::Tensor t = torch::from_blob(g.data(), {5}, torch::kFloat32).clone();
  return torch::outer(t, t).view({1, 1, 5, 5});
}

}  // namespace

torch::Tensor per_cell_attention(const torch::Tensor& ego, const torch::Tensor& partners,
                                 const torch::Tensor& valid) {
  const int64_t J = partners.size(0);
  if (J == 0) return ego;
  const torch::Tensor agents = torch::cat({ego, partners}, 0);  // [N,C,H,W]
  const double scale = 1.0 / std::sqrt(static_cast<double>(ego.size(1)));
  // Only the ego's query row is needed: <x_ego, x_j> per cell.
  const torch::Tensor scores = (agents * ego).sum(1, true) * scale;  // [N,1,H,W]
  const torch::Tensor weights = torch::softmax(scores + presence_bias(ego, valid, J), 0);
  return (weights * agents).sum(0, true);
}

V2VNetFusionImpl::V2VNetFusionImpl(const NetworkConfig& c) : rounds(c.v2v_rounds) {
  const int C = c.feature_channels;
  message = register_module("message", Pointwise(2 * C, C));
  message_dw = register_module(
      "message_dw", nn::Conv2d(nn::Conv2dOptions(C, C, 3).padding(1).groups(C).bias(false)));
  gate_z = register_module("gate_z", Pointwise(2 * C, C));
  gate_r = register_module("gate_r", Pointwise(2 * C, C));
  candidate = register_module("candidate", Pointwise(2 * C, C));
  torch::NoGradGuard guard;
  gate_z->bias.fill_(-2.0);
}

torch::Tensor V2VNetFusionImpl::forward(const torch::Tensor& ego, const torch::Tensor& partners,
                                        const torch::Tensor& valid) {
  const int64_t J = partners.size(0);
  if (J == 0) return ego;
  const torch::Tensor v =
      valid.defined() ? valid : torch::ones({J, 1, ego.size(2), ego.size(3)}, ego.options());
  const torch::Tensor count = v.sum(0, true);
  const torch::Tensor weight = v / count.clamp_min(1.0);      // mean over those present
  const torch::Tensor present = (count > 0).to(ego.dtype());  // no partner: h stays I_i
  torch::Tensor h = ego;
  for (int r = 0; r < rounds; ++r) {
    const torch::Tensor pair = torch::cat({h.expand({J, -1, -1, -1}), partners}, 1);
    const torch::Tensor m_j = torch::relu(message_dw->forward(message->forward(pair)));
    const torch::Tensor m = (m_j * weight).sum(0, true);
    const torch::Tensor hm = torch::cat({h, m}, 1);
    const torch::Tensor z = torch::sigmoid(gate_z->forward(hm)) * present;
    const torch::Tensor rr = torch::sigmoid(gate_r->forward(hm));
    const torch::Tensor n = torch::tanh(candidate->forward(torch::cat({rr * h, m}, 1)));
    h = (1 - z) * h + z * n;
  }
  return h;
}

DiscoNetFusionImpl::DiscoNetFusionImpl(const NetworkConfig& c) {
  const int C = c.feature_channels, quarter = std::max(1, C / 4);
  edge1 = register_module("edge1", Pointwise(2 * C, C));
  edge2 = register_module("edge2", Pointwise(C, quarter));
  edge3 = register_module("edge3", Pointwise(quarter, 1));
}

torch::Tensor DiscoNetFusionImpl::edge_logits(const torch::Tensor& ego,
                                              const torch::Tensor& agents) {
  const torch::Tensor pair = torch::cat({ego.expand({agents.size(0), -1, -1, -1}), agents}, 1);
  return edge3->forward(torch::relu(edge2->forward(torch::relu(edge1->forward(pair)))));
}

torch::Tensor DiscoNetFusionImpl::forward(const torch::Tensor& ego, const torch::Tensor& partners,
                                          const torch::Tensor& valid) {
  const int64_t J = partners.size(0);
  if (J == 0) return ego;
  const torch::Tensor agents = torch::cat({ego, partners}, 0);
  const torch::Tensor weights =
      torch::softmax(edge_logits(ego, agents) + presence_bias(ego, valid, J), 0);
  return (weights * agents).sum(0, true);
}

torch::Tensor where2comm_confidence(DetHead& det, const torch::Tensor& features) {
  torch::NoGradGuard no_grad;
  // The sender's confidence in eval mode: a training step's batch statistics of the
  // partners must not move the head's BN running statistics.
  const bool was_training = det->is_training();
  det->eval();
  const torch::Tensor logits = det->forward(features).first;  // [N,A,H,W]
  det->train(was_training);
  const torch::Tensor conf = std::get<0>(torch::sigmoid(logits).max(1, true));
  return F::conv2d(conf, gaussian_5x5(), F::Conv2dFuncOptions().padding(2));
}

}  // namespace coopsim::core_model
