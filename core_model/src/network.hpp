#pragma once
// The CORE network modules (private: torch). One backbone and heads shared by every
// method; only the fusion module differs (see CoreNet).
#include <torch/torch.h>

#include "coopsim/core_model/config.hpp"

namespace coopsim::core_model {

// A 1x1 convolution with weight [out, in]; also the compute of the stride-s
// transposed convs (pointwise + pixel shuffle), whose own CPU kernel was 5-10x slower.
struct PointwiseImpl : torch::nn::Module {
  PointwiseImpl(int in, int out, bool bias = true);
  torch::Tensor forward(const torch::Tensor& x);
  torch::Tensor weight, bias;
};
TORCH_MODULE(Pointwise);

// 3x3 (or k x k) conv + BN + ReLU.
struct ConvBnReluImpl : torch::nn::Module {
  ConvBnReluImpl(int in, int out, int kernel, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv{nullptr};
  torch::nn::BatchNorm2d bn{nullptr};
};
TORCH_MODULE(ConvBnRelu);

// Transposed conv with kernel = stride (s) + BN + ReLU: exact upsampling by s. Such a
// deconv is a pointwise map to out*s*s channels followed by a pixel shuffle, which is
// how it is computed (same function, far faster on CPU).
struct DeconvBnReluImpl : torch::nn::Module {
  DeconvBnReluImpl(int in, int out, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  int stride = 1;
  Pointwise deconv{nullptr};
  torch::nn::BatchNorm2d bn{nullptr};
};
TORCH_MODULE(DeconvBnRelu);

// f_ENC: 3x3 conv + BN + ReLU per configured stride.
struct EncoderImpl : torch::nn::Module {
  EncoderImpl(int in_channels, const NetworkConfig& c);
  torch::Tensor forward(torch::Tensor x);
  torch::nn::Sequential layers;
};
TORCH_MODULE(Encoder);

// f_COM (channel part): 1x1 C -> C' then a 3x3 stage with the message stride. ReLU
// outputs are >= 0, so channel-summed |activation| = channel sum.
struct CompressorImpl : torch::nn::Module {
  explicit CompressorImpl(const NetworkConfig& c);
  torch::Tensor forward(const torch::Tensor& x);
  Pointwise squeeze{nullptr};
  torch::nn::BatchNorm2d squeeze_bn{nullptr};
  ConvBnRelu down{nullptr};
};
TORCH_MODULE(Compressor);

// Receiver side: (scattered) C' message grid -> transposed conv back to the feature
// grid -> 1x1 to C.
struct DecompressorImpl : torch::nn::Module {
  explicit DecompressorImpl(const NetworkConfig& c);
  torch::Tensor forward(const torch::Tensor& x);
  DeconvBnRelu up{nullptr};
  Pointwise expand{nullptr};
  torch::nn::BatchNorm2d expand_bn{nullptr};
};
TORCH_MODULE(Decompressor);

// f_COL, Sec. 3.3: P = softmax(1x1 convs)[object channel], R = 1 - P,
// M(j->i) = R_i * P_j, update_j = DConv_lxl(W1 [I_i, I_j->i]) * (W2 I_j->i) * M + I_i,
// DConv depthwise (groups = C) 2C -> C; result = average over the partners that have
// data at a cell (weights = their validity masks; no partner there: I_i). The DConv
// weights live in a Conv2d [C, 2, l, l] but are applied as l*l shifted multiply-adds
// (grouped conv with 2 channels per group was ~25 ms at 128 x 128 on one core).
struct CollaborationImpl : torch::nn::Module {
  explicit CollaborationImpl(const NetworkConfig& c);
  torch::Tensor confidence(const torch::Tensor& x);  // [N,1,H,W] in [0,1]
  // ego [1,C,H,W], partners [J,C,H,W] (J may be 0), valid [J,1,H,W] in [0,1]
  // (undefined: every partner everywhere) -> [1,C,H,W]
  torch::Tensor forward(const torch::Tensor& ego, const torch::Tensor& partners,
                        const torch::Tensor& valid = {});
  torch::Tensor depthwise_pairs(const torch::Tensor& a);  // DConv of [J,2C,H,W]
  Pointwise conf1{nullptr}, conf2{nullptr}, w1{nullptr}, w2{nullptr};
  torch::nn::Conv2d dconv{nullptr};
};
TORCH_MODULE(Collaboration);

// f_REC: 3 x [transposed conv (2x2 stride 2 while upsampling is needed, else 1x1) +
// 3x3 conv, BN, ReLU], then a linear 1x1 to the BEV channels.
struct ReconDecoderImpl : torch::nn::Module {
  ReconDecoderImpl(const NetworkConfig& c, int bev_channels);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Sequential blocks;
  Pointwise out{nullptr};
};
TORCH_MODULE(ReconDecoder);

struct DetHeadImpl : torch::nn::Module {
  DetHeadImpl(const NetworkConfig& c, int anchors_per_cell);
  // -> {cls logits [1,A,H,W], reg [1,7A,H,W]}
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x);
  torch::nn::Sequential trunk;
  Pointwise cls{nullptr}, reg{nullptr};
};
TORCH_MODULE(DetHead);

// seg_layers 3x3 conv + BN + ReLU at the feature grid (C -> seg_channels), an upsampling
// deconv to the BEV input grid, a 3x3 conv + BN + ReLU there when seg_layers > 1, and
// pointwise logits (a 3x3 conv with 4 outputs at 256 x 256 cost ~10 ms in oneDNN).
struct SegHeadImpl : torch::nn::Module {
  explicit SegHeadImpl(const NetworkConfig& c);
  torch::Tensor forward(const torch::Tensor& x);  // [1,4,h,w]
  torch::nn::Sequential layers;
  Pointwise logits{nullptr};
};
TORCH_MODULE(SegHead);

// The whole network for one method. Modules a method does not use are not created
// (so a checkpoint holds exactly what the method trains).
struct V2VNetFusionImpl;
struct DiscoNetFusionImpl;
struct CoreNetImpl : torch::nn::Module {
  explicit CoreNetImpl(const CoreConfig& c);
  bool sends_features() const;  // every method but none, early and late
  // Warped partner features and their validity masks (CoreModel::Impl::receive) ->
  // fused ego-frame features; J = 0 gives `ego`. A masked partner cell never weighs in.
  torch::Tensor fuse(const torch::Tensor& ego, const torch::Tensor& warped_partners,
                     const torch::Tensor& valid = {});
  // where2comm: the senders' confidence on the message grid [N,1,h',w'] of their own
  // features [N,C,h,w] (max-pooled over the compressor stride).
  torch::Tensor message_confidence(const torch::Tensor& features, int compressor_stride);

  Method method;
  Encoder encoder{nullptr};
  Compressor compressor{nullptr};
  Decompressor decompressor{nullptr};
  Collaboration collab{nullptr};
  std::shared_ptr<V2VNetFusionImpl> v2v;      // v2vnet only (fusion_baselines.hpp)
  std::shared_ptr<DiscoNetFusionImpl> disco;  // disconet only
  ReconDecoder recon{nullptr};
  DetHead det{nullptr};
  SegHead seg{nullptr};
};
TORCH_MODULE(CoreNet);

}  // namespace coopsim::core_model
