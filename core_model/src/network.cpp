#include "network.hpp"

#include <cmath>

namespace coopsim::core_model {

namespace nn = torch::nn;

ConvBnReluImpl::ConvBnReluImpl(int in, int out, int kernel, int stride) {
  conv = register_module(
      "conv",
      nn::Conv2d(
          nn::Conv2dOptions(in, out, kernel).stride(stride).padding(kernel / 2).bias(false)));
  bn = register_module("bn", nn::BatchNorm2d(out));
}
torch::Tensor ConvBnReluImpl::forward(const torch::Tensor& x) {
  return torch::relu(bn->forward(conv->forward(x)));
}

DeconvBnReluImpl::DeconvBnReluImpl(int in, int out, int stride) {
  deconv = register_module(
      "deconv",
      nn::ConvTranspose2d(nn::ConvTranspose2dOptions(in, out, stride).stride(stride).bias(false)));
  bn = register_module("bn", nn::BatchNorm2d(out));
}
torch::Tensor DeconvBnReluImpl::forward(const torch::Tensor& x) {
  return torch::relu(bn->forward(deconv->forward(x)));
}

EncoderImpl::EncoderImpl(int in_channels, const NetworkConfig& c) {
  int in = in_channels;
  for (int s : c.encoder_strides) {
    layers->push_back(ConvBnRelu(in, c.feature_channels, 3, s));
    in = c.feature_channels;
  }
  register_module("layers", layers);
}
torch::Tensor EncoderImpl::forward(torch::Tensor x) {
  return layers->forward(x);
}

CompressorImpl::CompressorImpl(const NetworkConfig& c) {
  squeeze = register_module("squeeze", ConvBnRelu(c.feature_channels, c.message_channels, 1, 1));
  down = register_module("down", ConvBnRelu(c.message_channels, c.message_channels,
                                            c.compressor_stride == 1 ? 1 : 3, c.compressor_stride));
}
torch::Tensor CompressorImpl::forward(const torch::Tensor& x) {
  return down->forward(squeeze->forward(x));
}

DecompressorImpl::DecompressorImpl(const NetworkConfig& c) {
  up = register_module("up",
                       DeconvBnRelu(c.message_channels, c.message_channels, c.compressor_stride));
  expand = register_module("expand", ConvBnRelu(c.message_channels, c.feature_channels, 1, 1));
}
torch::Tensor DecompressorImpl::forward(const torch::Tensor& x) {
  return expand->forward(up->forward(x));
}

CollaborationImpl::CollaborationImpl(const NetworkConfig& c) {
  const int C = c.feature_channels, half = std::max(1, C / 2);
  conf->push_back(nn::Conv2d(nn::Conv2dOptions(C, half, 1)));
  conf->push_back(nn::ReLU());
  conf->push_back(nn::Conv2d(nn::Conv2dOptions(half, 2, 1)));
  register_module("conf", conf);
  w1 = register_module("w1", nn::Conv2d(nn::Conv2dOptions(2 * C, 2 * C, 1)));
  dconv = register_module(
      "dconv",
      nn::Conv2d(
          nn::Conv2dOptions(2 * C, C, c.collab_kernel).padding(c.collab_kernel / 2).groups(C)));
  w2 = register_module("w2", nn::Conv2d(nn::Conv2dOptions(C, C, 1)));
}

torch::Tensor CollaborationImpl::confidence(const torch::Tensor& x) {
  // Two-way softmax over {empty, object}: the object probability is P in [0, 1].
  return torch::softmax(conf->forward(x), 1).narrow(1, 1, 1);
}

torch::Tensor CollaborationImpl::forward(const torch::Tensor& ego, const torch::Tensor& partners) {
  const int64_t J = partners.size(0);
  if (J == 0) return ego;  // nothing to attend to: the single-agent path, bit for bit
  const torch::Tensor request = 1.0 - confidence(ego);        // R_i [1,1,H,W]
  const torch::Tensor mask = request * confidence(partners);  // M(j->i) [J,1,H,W]
  const torch::Tensor a = w1->forward(torch::cat({ego.expand({J, -1, -1, -1}), partners}, 1));
  const torch::Tensor update = dconv->forward(a) * w2->forward(partners) * mask;
  // avg_j (update_j + I_i) = I_i + avg_j update_j
  return ego + update.mean(0, true);
}

ReconDecoderImpl::ReconDecoderImpl(const NetworkConfig& c, int bev_channels) {
  int in = c.feature_channels, up = c.feature_stride();
  for (int b = 0; b < 3; ++b) {
    const int s = up > 1 ? 2 : 1;
    up /= s;
    blocks->push_back(DeconvBnRelu(in, c.recon_channels, s));
    blocks->push_back(ConvBnRelu(c.recon_channels, c.recon_channels, 3, 1));
    in = c.recon_channels;
  }
  register_module("blocks", blocks);
  out = register_module("out", nn::Conv2d(nn::Conv2dOptions(c.recon_channels, bev_channels, 1)));
}
torch::Tensor ReconDecoderImpl::forward(const torch::Tensor& x) {
  return out->forward(blocks->forward(x));
}

DetHeadImpl::DetHeadImpl(const NetworkConfig& c) {
  const int C = c.feature_channels;
  for (int i = 0; i < c.det_head_layers; ++i) trunk->push_back(ConvBnRelu(C, C, 3, 1));
  trunk->push_back(nn::Identity());
  register_module("trunk", trunk);
  cls = register_module("cls", nn::Conv2d(nn::Conv2dOptions(C, 2, 1)));
  reg = register_module("reg", nn::Conv2d(nn::Conv2dOptions(C, 14, 1)));
  // Focal-loss prior (RetinaNet): start at p = 0.01 so the many negatives don't swamp.
  torch::NoGradGuard guard;
  cls->bias.fill_(-std::log((1.0 - 0.01) / 0.01));
}
std::pair<torch::Tensor, torch::Tensor> DetHeadImpl::forward(const torch::Tensor& x) {
  const torch::Tensor t = trunk->forward(x);
  return {cls->forward(t), reg->forward(t)};
}

SegHeadImpl::SegHeadImpl(const NetworkConfig& c) {
  layers->push_back(DeconvBnRelu(c.feature_channels, c.seg_channels, c.feature_stride()));
  for (int i = 0; i < c.seg_layers; ++i)
    layers->push_back(ConvBnRelu(c.seg_channels, c.seg_channels, 3, 1));
  register_module("layers", layers);
  logits = register_module(
      "logits", nn::Conv2d(nn::Conv2dOptions(c.seg_channels, kSegClasses, 3).padding(1)));
}
torch::Tensor SegHeadImpl::forward(const torch::Tensor& x) {
  return logits->forward(layers->forward(x));
}

CoreNetImpl::CoreNetImpl(const CoreConfig& c) : method(c.method) {
  encoder = register_module("encoder", Encoder(c.bev.channels(), c.net));
  if (sends_features()) {
    compressor = register_module("compressor", Compressor(c.net));
    decompressor = register_module("decompressor", Decompressor(c.net));
  }
  if (method == Method::kCore || method == Method::kCoreNoRecon)
    collab = register_module("collab", Collaboration(c.net));
  if (method == Method::kCore)
    recon = register_module("recon", ReconDecoder(c.net, c.bev.channels()));
  det = register_module("det", DetHead(c.net));
  seg = register_module("seg", SegHead(c.net));
}

bool CoreNetImpl::sends_features() const {
  return method == Method::kFCooper || method == Method::kCore || method == Method::kCoreNoRecon;
}

torch::Tensor CoreNetImpl::fuse(const torch::Tensor& ego, const torch::Tensor& warped) {
  if (!warped.defined() || warped.size(0) == 0) return ego;
  if (method == Method::kFCooper)  // F-Cooper: element-wise max over all agents
    return std::get<0>(torch::cat({ego, warped}, 0).max(0, true));
  if (collab) return collab->forward(ego, warped);
  return ego;
}

}  // namespace coopsim::core_model
