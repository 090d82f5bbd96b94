#pragma once
// The CORE paper's other collaboration baselines as fusion modules of the one backbone
// (private: torch). Each takes the ego's features [1,C,H,W], the warped, decompressed
// partner features [J,C,H,W] and their validity [J,1,H,W] in [0,1] (undefined: valid
// everywhere; receive() in model.cpp), and returns fused ego features [1,C,H,W]. A cell
// no partner has data for keeps the ego's features, and J = 0 returns `ego` itself: the
// single-agent path, bit for bit. Where2comm's fusion is per_cell_attention; what makes
// it Where2comm is its cell selection (confidence_cells in ops.hpp).
#include <torch/torch.h>

#include "coopsim/core_model/config.hpp"
#include "network.hpp"

namespace coopsim::core_model {

// OPV2V's attentive fusion (Xu et al. 2022, AttFusion): at every cell, scaled
// dot-product self-attention over the agents' feature vectors there, with no learnt
// projection (as in the OPV2V code), and the ego's output row kept:
//   out_i = sum_j softmax_j(<x_i, x_j> / sqrt(C) + log valid_j) x_j,  j in {ego, partners}.
// log valid_j drops partners without data at the cell (valid 0 -> weight exactly 0) and
// down-weights the bilinear border of a warped message.
torch::Tensor per_cell_attention(const torch::Tensor& ego, const torch::Tensor& partners,
                                 const torch::Tensor& valid);

// V2VNet (Wang et al. 2020), the smallest faithful variant that fits the CPU budget,
// named "ego-centric V2VNet": the partners' hidden states are their received features
// (one communication round, as every method here has one message per step), and the
// ego's hidden state h (initially its own features) is updated for `rounds` rounds:
//   m_j = ReLU(DW3x3(W_m [h, x_j]))                spatially aware message per partner
//   m   = sum_j valid_j m_j / max(1, sum_j valid_j)  mean over the partners present
//   z = sigma(W_z [h, m]) * present,  r = sigma(W_r [h, m]),  n = tanh(W_n [r h, m])
//   h   = (1 - z) h + z n                         ConvGRU update (1x1 gates)
// The paper's ConvGRU has 3x3 gate convs over 2C channels (~0.9 GMAC a round at 128 x
// 128); the depthwise 3x3 on the message keeps its spatial awareness at ~1/8 of that.
// z's bias starts at -2 (z ~ 0.12) so the untrained update starts near the ego's input.
struct V2VNetFusionImpl : torch::nn::Module {
  explicit V2VNetFusionImpl(const NetworkConfig& c);
  torch::Tensor forward(const torch::Tensor& ego, const torch::Tensor& partners,
                        const torch::Tensor& valid);
  int rounds = 2;
  Pointwise message{nullptr}, gate_z{nullptr}, gate_r{nullptr}, candidate{nullptr};
  torch::nn::Conv2d message_dw{nullptr};
};
TORCH_MODULE(V2VNetFusion);

// DiscoNet (Li et al. 2021), the student's fusion: a learnt per-cell edge weight for
// every agent j (ego included) from the pair [x_i, x_j] (1x1 convs 2C -> C -> C/4 -> 1,
// as the DiscoNet code's PixelWeightedFusionSoftmax), a softmax over the agents
// present at the cell, and the weighted sum. Training pulls the fused map toward an
// early-fusion teacher's (distill.hpp; `coopsim train` refuses disconet without one).
struct DiscoNetFusionImpl : torch::nn::Module {
  explicit DiscoNetFusionImpl(const NetworkConfig& c);
  torch::Tensor edge_logits(const torch::Tensor& ego, const torch::Tensor& agents);  // [N,1,H,W]
  torch::Tensor forward(const torch::Tensor& ego, const torch::Tensor& partners,
                        const torch::Tensor& valid);
  Pointwise edge1{nullptr}, edge2{nullptr}, edge3{nullptr};
};
TORCH_MODULE(DiscoNetFusion);

// Where2comm's spatial confidence map of an agent's own features [N,C,H,W]: the detection
// head's object probability, max over anchors, smoothed by a 5 x 5 Gaussian (sigma 1),
// as the Where2comm code does before thresholding -> [N,1,H,W] in [0,1]. No gradient:
// the selection it drives is discrete.
torch::Tensor where2comm_confidence(DetHead& det, const torch::Tensor& features);

}  // namespace coopsim::core_model
