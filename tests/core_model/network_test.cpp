#include <gtest/gtest.h>

#include "losses.hpp"
#include "model_impl.hpp"
#include "ops.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;
using coopsim::core_model::synth::small_config;

TEST(Network, ModuleShapesOnTheSmallGrid) {
  const CoreConfig c = small_config(Method::kCore);  // 64 x 64 input, C = 16, C' = 8
  CoreModel model(c);
  CoreNet& net = model.impl().net;
  torch::NoGradGuard g;
  const torch::Tensor x = torch::rand({3, 11, 64, 64});
  const torch::Tensor f = net->encoder->forward(x);
  EXPECT_EQ(f.sizes(), (std::vector<int64_t>{3, 16, 32, 32}));
  const torch::Tensor m = net->compressor->forward(f);
  EXPECT_EQ(m.sizes(), (std::vector<int64_t>{3, 8, 16, 16}));
  EXPECT_EQ(net->decompressor->forward(m).sizes(), f.sizes());
  EXPECT_EQ(net->collab->forward(f.narrow(0, 0, 1), f.narrow(0, 1, 2)).sizes(),
            (std::vector<int64_t>{1, 16, 32, 32}));
  EXPECT_EQ(net->recon->forward(f).sizes(), x.sizes());
  const auto [cls, reg] = net->det->forward(f);
  const int64_t A = c.detection.anchors_per_cell();
  EXPECT_EQ(cls.sizes(), (std::vector<int64_t>{3, A, 32, 32}));
  EXPECT_EQ(reg.sizes(), (std::vector<int64_t>{3, 7 * A, 32, 32}));
  EXPECT_EQ(net->seg->forward(f).sizes(), (std::vector<int64_t>{3, 4, 64, 64}));
  EXPECT_EQ(model.impl().anchors.size(), static_cast<size_t>(A) * 32 * 32);
}

TEST(Network, SelectionKeepsTopKThenUniformR) {
  torch::manual_seed(1);
  CompressionConfig c;
  c.top_k = 0.5;
  c.uniform = 0.5;
  // Activation = cell index: the top half are cells 128..255 of a 16 x 16 grid.
  const torch::Tensor msg =
      torch::arange(256, torch::kFloat32).view({1, 16, 16}).expand({4, 16, 16});
  const torch::Tensor cells = select_cells(msg, c);
  ASSERT_EQ(cells.numel(), 64);
  EXPECT_GE(cells.min().item<int64_t>(), 128);
  EXPECT_TRUE((cells.narrow(0, 1, 63) > cells.narrow(0, 0, 63)).all().item<bool>());  // sorted
  c.top_k = c.uniform = 1.0;
  EXPECT_EQ(select_cells(msg, c).numel(), 256);
  const torch::Tensor mask = selection_mask(msg.unsqueeze(0), c);
  EXPECT_EQ(mask.sum().item<float>(), 256.0f);
}

TEST(Network, GradientsReachEveryTrainableParameter) {
  CoreConfig c = small_config(Method::kCore);
  CoreModel model(c);
  CoreModel::Impl& m = model.impl();
  m.net->train();
  using synth::car;
  const TrainingSample s = synth::scene_sample({car(3, 1, 0.2), car(-6, -4, 1.6)}, c.bev.grid, 9);
  const PreparedSample p = prepare_sample(m, s);
  ASSERT_EQ(p.bev_partners.size(0), 1);
  ASSERT_GT(p.positives, 0);
  const LossTerms l = forward_loss(m, p, 1.0);
  EXPECT_GT(l.recon.item<float>(), 0.0f);
  EXPECT_GT(l.seg.item<float>(), 0.0f);
  EXPECT_GT(l.reg.item<float>(), 0.0f);
  l.total.backward();
  int checked = 0;
  for (const auto& kv : m.net->named_parameters()) {
    ASSERT_TRUE(kv.value().grad().defined()) << kv.key();
    EXPECT_GT(kv.value().grad().abs().sum().item<double>(), 0.0) << kv.key();
    ++checked;
  }
  EXPECT_GT(checked, 40);
}

TEST(Network, CollaborationIsAnAverageOverPartners) {
  CoreModel model(small_config(Method::kCore));
  Collaboration& col = model.impl().net->collab;
  torch::NoGradGuard g;
  const torch::Tensor ego = torch::rand({1, 16, 32, 32});
  EXPECT_TRUE(torch::equal(col->forward(ego, torch::zeros({0, 16, 32, 32})), ego));
  const torch::Tensor a = torch::rand({1, 16, 32, 32}), b = torch::rand({1, 16, 32, 32});
  const torch::Tensor ab = col->forward(ego, torch::cat({a, b}));
  const torch::Tensor ba = col->forward(ego, torch::cat({b, a}));
  EXPECT_LT((ab - ba).abs().max().item<float>(), 1e-5f);
  // avg_j(update_j + I) == mean of the single-partner results.
  const torch::Tensor mean = 0.5 * (col->forward(ego, a) + col->forward(ego, b));
  EXPECT_LT((ab - mean).abs().max().item<float>(), 1e-5f);
  for (int J = 1; J <= 7; ++J)
    EXPECT_EQ(col->forward(ego, torch::rand({J, 16, 32, 32})).sizes(), ego.sizes());
}
