#pragma once
// The CORE network modules (private: torch). One backbone and heads shared by every
// method; only the fusion module differs (see CoreNet).
#include <torch/torch.h>

#include "coopsim/core_model/config.hpp"

namespace coopsim::core_model {

// 3x3 (or k x k) conv + BN + ReLU.
struct ConvBnReluImpl : torch::nn::Module {
  ConvBnReluImpl(int in, int out, int kernel, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Conv2d conv{nullptr};
  torch::nn::BatchNorm2d bn{nullptr};
};
TORCH_MODULE(ConvBnRelu);

// Transposed conv (kernel = stride) + BN + ReLU: exact upsampling by `stride`.
struct DeconvBnReluImpl : torch::nn::Module {
  DeconvBnReluImpl(int in, int out, int stride);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::ConvTranspose2d deconv{nullptr};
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
  ConvBnRelu squeeze{nullptr}, down{nullptr};
};
TORCH_MODULE(Compressor);

// Receiver side: (scattered) C' message grid -> transposed conv back to the feature
// grid -> 1x1 to C.
struct DecompressorImpl : torch::nn::Module {
  explicit DecompressorImpl(const NetworkConfig& c);
  torch::Tensor forward(const torch::Tensor& x);
  DeconvBnRelu up{nullptr};
  ConvBnRelu expand{nullptr};
};
TORCH_MODULE(Decompressor);

// f_COL, Sec. 3.3: P = softmax(1x1 convs)[object channel], R = 1 - P,
// M(j->i) = R_i * P_j, update_j = DConv_lxl(W1 [I_i, I_j->i]) * (W2 I_j->i) * M + I_i,
// DConv depthwise (groups = C) 2C -> C; result = average over partners.
struct CollaborationImpl : torch::nn::Module {
  explicit CollaborationImpl(const NetworkConfig& c);
  torch::Tensor confidence(const torch::Tensor& x);  // [N,1,H,W] in [0,1]
  // ego [1,C,H,W], partners [J,C,H,W] (J may be 0) -> [1,C,H,W]
  torch::Tensor forward(const torch::Tensor& ego, const torch::Tensor& partners);
  torch::nn::Sequential conf;
  torch::nn::Conv2d w1{nullptr}, dconv{nullptr}, w2{nullptr};
};
TORCH_MODULE(Collaboration);

// f_REC: 3 x [transposed conv (2x2 stride 2 while upsampling is needed, else 1x1) +
// 3x3 conv, BN, ReLU], then a linear 1x1 to the BEV channels.
struct ReconDecoderImpl : torch::nn::Module {
  ReconDecoderImpl(const NetworkConfig& c, int bev_channels);
  torch::Tensor forward(const torch::Tensor& x);
  torch::nn::Sequential blocks;
  torch::nn::Conv2d out{nullptr};
};
TORCH_MODULE(ReconDecoder);

struct DetHeadImpl : torch::nn::Module {
  explicit DetHeadImpl(const NetworkConfig& c);
  // -> {cls logits [1,A,H,W], reg [1,7A,H,W]}
  std::pair<torch::Tensor, torch::Tensor> forward(const torch::Tensor& x);
  torch::nn::Sequential trunk;
  torch::nn::Conv2d cls{nullptr}, reg{nullptr};
};
TORCH_MODULE(DetHead);

// Upsampling deconv to the BEV input grid, seg_layers 3x3 conv + BN + ReLU, 3x3 logits.
struct SegHeadImpl : torch::nn::Module {
  explicit SegHeadImpl(const NetworkConfig& c);
  torch::Tensor forward(const torch::Tensor& x);  // [1,4,h,w]
  torch::nn::Sequential layers;
  torch::nn::Conv2d logits{nullptr};
};
TORCH_MODULE(SegHead);

// The whole network for one method. Modules a method does not use are not created
// (so a checkpoint holds exactly what the method trains).
struct CoreNetImpl : torch::nn::Module {
  explicit CoreNetImpl(const CoreConfig& c);
  bool sends_features() const;  // fcooper, core, core_norecon
  // Partners' features (own frames) -> fused ego-frame features; J = 0 gives `ego`.
  torch::Tensor fuse(const torch::Tensor& ego, const torch::Tensor& warped_partners);

  Method method;
  Encoder encoder{nullptr};
  Compressor compressor{nullptr};
  Decompressor decompressor{nullptr};
  Collaboration collab{nullptr};
  ReconDecoder recon{nullptr};
  DetHead det{nullptr};
  SegHead seg{nullptr};
};
TORCH_MODULE(CoreNet);

}  // namespace coopsim::core_model
