#include "network.hpp"

#include <cmath>

#include "fusion_baselines.hpp"

namespace coopsim::core_model {

namespace nn = torch::nn;

PointwiseImpl::PointwiseImpl(int in, int out, bool with_bias) {
  // Conv2d's default init (kaiming uniform, a = sqrt(5)) reduces to U(+-1/sqrt(in)).
  const double bound = 1.0 / std::sqrt(static_cast<double>(in));
  weight = register_parameter("weight", torch::empty({out, in}).uniform_(-bound, bound));
  if (with_bias) bias = register_parameter("bias", torch::empty({out}).uniform_(-bound, bound));
}
torch::Tensor PointwiseImpl::forward(const torch::Tensor& x) {
  const torch::Tensor w = weight.view({weight.size(0), weight.size(1), 1, 1});
  // Single-threaded 1x1 convs of small batches go to aten's BLAS path, measured ~20x
  // slower here than oneDNN (profile: _slow_conv2d_forward); inference calls oneDNN.
  if (!torch::GradMode::is_enabled() && x.is_contiguous())
    return at::mkldnn_convolution(x, w, bias, {0, 0}, {1, 1}, {1, 1}, 1);
  return torch::conv2d(x, w, bias);
}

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

DeconvBnReluImpl::DeconvBnReluImpl(int in, int out, int s) : stride(s) {
  deconv = register_module("deconv", Pointwise(in, out * s * s, false));
  bn = register_module("bn", nn::BatchNorm2d(out));
}
torch::Tensor DeconvBnReluImpl::forward(const torch::Tensor& x) {
  torch::Tensor y = deconv->forward(x);
  if (stride > 1) y = torch::pixel_shuffle(y, stride);
  return torch::relu(bn->forward(y));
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
  squeeze = register_module("squeeze", Pointwise(c.feature_channels, c.message_channels, false));
  squeeze_bn = register_module("squeeze_bn", nn::BatchNorm2d(c.message_channels));
  down = register_module("down", ConvBnRelu(c.message_channels, c.message_channels,
                                            c.compressor_stride == 1 ? 1 : 3, c.compressor_stride));
}
torch::Tensor CompressorImpl::forward(const torch::Tensor& x) {
  return down->forward(torch::relu(squeeze_bn->forward(squeeze->forward(x))));
}

DecompressorImpl::DecompressorImpl(const NetworkConfig& c) {
  up = register_module("up",
                       DeconvBnRelu(c.message_channels, c.message_channels, c.compressor_stride));
  expand = register_module("expand", Pointwise(c.message_channels, c.feature_channels, false));
  expand_bn = register_module("expand_bn", nn::BatchNorm2d(c.feature_channels));
}
torch::Tensor DecompressorImpl::forward(const torch::Tensor& x) {
  return torch::relu(expand_bn->forward(expand->forward(up->forward(x))));
}

CollaborationImpl::CollaborationImpl(const NetworkConfig& c) {
  const int C = c.feature_channels, half = std::max(1, C / 2);
  conf1 = register_module("conf1", Pointwise(C, half));
  conf2 = register_module("conf2", Pointwise(half, 2));
  w1 = register_module("w1", Pointwise(2 * C, 2 * C));
  dconv = register_module(
      "dconv",
      nn::Conv2d(
          nn::Conv2dOptions(2 * C, C, c.collab_kernel).padding(c.collab_kernel / 2).groups(C)));
  w2 = register_module("w2", Pointwise(C, C));
}

torch::Tensor CollaborationImpl::confidence(const torch::Tensor& x) {
  // Two-way softmax over {empty, object}: the object probability is P in [0, 1].
  return torch::softmax(conf2->forward(torch::relu(conf1->forward(x))), 1).narrow(1, 1, 1);
}

torch::Tensor CollaborationImpl::depthwise_pairs(const torch::Tensor& a) {
  // out[c] = b[c] + sum_{dy,dx} w[c,0,dy,dx] a[2c](+dy,+dx) + w[c,1,dy,dx] a[2c+1](+dy,+dx),
  // exactly Conv2d(2C, C, l, padding l/2, groups C).
  const int64_t J = a.size(0), C = a.size(1) / 2, H = a.size(2), W = a.size(3);
  const int64_t l = dconv->weight.size(2), p = l / 2;
  const torch::Tensor padded =
      torch::constant_pad_nd(a, {p, p, p, p}).view({J, C, 2, H + 2 * p, W + 2 * p});
  const torch::Tensor w = dconv->weight;  // [C, 2, l, l]
  torch::Tensor out = dconv->bias.view({1, C, 1, 1}).expand({J, C, H, W}).clone();
  for (int64_t k = 0; k < 2; ++k) {
    const torch::Tensor plane = padded.select(2, k);
    for (int64_t dy = 0; dy < l; ++dy)
      for (int64_t dx = 0; dx < l; ++dx)
        out.addcmul_(plane.narrow(2, dy, H).narrow(3, dx, W),
                     w.select(1, k).select(1, dy).select(1, dx).view({1, C, 1, 1}));
  }
  return out;
}

torch::Tensor CollaborationImpl::forward(const torch::Tensor& ego, const torch::Tensor& partners,
                                         const torch::Tensor& valid) {
  const int64_t J = partners.size(0);
  if (J == 0) return ego;  // nothing to attend to: the single-agent path, bit for bit
  const torch::Tensor request = 1.0 - confidence(ego);        // R_i [1,1,H,W]
  const torch::Tensor mask = request * confidence(partners);  // M(j->i) [J,1,H,W]
  const torch::Tensor a = w1->forward(torch::cat({ego.expand({J, -1, -1, -1}), partners}, 1));
  const torch::Tensor update = depthwise_pairs(a) * w2->forward(partners) * mask;
  // avg_j (update_j + I_i) = I_i + avg_j update_j
  if (!valid.defined()) return ego + update.mean(0, true);
  // A zero (unsent) partner cell still has P_j, W2 0 and the DConv bias != 0: weigh each
  // update by its validity, average over the partners present (a soft border counts
  // partially), and leave I_i alone where none is.
  const torch::Tensor present = valid.sum(0, true).clamp_min(1.0);
  return ego + (update * valid).sum(0, true) / present;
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
  out = register_module("out", Pointwise(c.recon_channels, bev_channels));
}
torch::Tensor ReconDecoderImpl::forward(const torch::Tensor& x) {
  return out->forward(blocks->forward(x));
}

DetHeadImpl::DetHeadImpl(const NetworkConfig& c, int anchors_per_cell) {
  const int C = c.feature_channels;
  for (int i = 0; i < c.det_head_layers; ++i) trunk->push_back(ConvBnRelu(C, C, 3, 1));
  trunk->push_back(nn::Identity());
  register_module("trunk", trunk);
  cls = register_module("cls", Pointwise(C, anchors_per_cell));
  reg = register_module("reg", Pointwise(C, 7 * anchors_per_cell));  // kBoxCode per anchor
  // Focal-loss prior (RetinaNet): start at p = 0.01 so the many negatives don't swamp.
  torch::NoGradGuard guard;
  cls->bias.fill_(-std::log((1.0 - 0.01) / 0.01));
}
std::pair<torch::Tensor, torch::Tensor> DetHeadImpl::forward(const torch::Tensor& x) {
  const torch::Tensor t = trunk->forward(x);
  return {cls->forward(t), reg->forward(t)};
}

SegHeadImpl::SegHeadImpl(const NetworkConfig& c) {
  int in = c.feature_channels;
  if (c.seg_layers > 0) {
    layers->push_back(ConvBnRelu(in, c.seg_channels, 3, 1));
    in = c.seg_channels;
  }
  layers->push_back(DeconvBnRelu(in, c.seg_channels, c.feature_stride()));
  for (int i = 1; i < c.seg_layers; ++i)
    layers->push_back(ConvBnRelu(c.seg_channels, c.seg_channels, 3, 1));
  register_module("layers", layers);
  logits = register_module("logits", Pointwise(c.seg_channels, kSegClasses));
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
  if (method == Method::kV2VNet)
    v2v = register_module("v2v", std::make_shared<V2VNetFusionImpl>(c.net));
  if (method == Method::kDiscoNet)
    disco = register_module("disco", std::make_shared<DiscoNetFusionImpl>(c.net));
  if (method == Method::kCore)
    recon = register_module("recon", ReconDecoder(c.net, c.bev.channels()));
  det = register_module("det", DetHead(c.net, c.detection.anchors_per_cell()));
  seg = register_module("seg", SegHead(c.net));
}

bool CoreNetImpl::sends_features() const {
  return core_model::sends_features(method);
}

torch::Tensor CoreNetImpl::fuse(const torch::Tensor& ego, const torch::Tensor& warped,
                                const torch::Tensor& valid) {
  if (!warped.defined() || warped.size(0) == 0) return ego;
  // F-Cooper: element-wise max over all agents. Masked partner cells are exactly 0
  // (receive) and every feature is a ReLU output >= 0, so max(ego, 0) = ego: a cell
  // without data never wins the max.
  if (method == Method::kFCooper) return std::get<0>(torch::cat({ego, warped}, 0).max(0, true));
  if (collab) return collab->forward(ego, warped, valid);
  if (v2v) return v2v->forward(ego, warped, valid);
  if (disco) return disco->forward(ego, warped, valid);
  if (method == Method::kAttFuse || method == Method::kWhere2comm)
    return per_cell_attention(ego, warped, valid);
  return ego;
}

torch::Tensor CoreNetImpl::message_confidence(const torch::Tensor& features, int stride) {
  const torch::Tensor conf = where2comm_confidence(det, features);
  return stride > 1 ? torch::nn::functional::max_pool2d(
                          conf, torch::nn::functional::MaxPool2dFuncOptions(stride))
                    : conf;
}

}  // namespace coopsim::core_model
