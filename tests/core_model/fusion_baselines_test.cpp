// The CORE paper's other baselines (attfuse, v2vnet, disconet, where2comm) as fusion
// modules of the one backbone: shapes, gradients, the single-agent path with zero
// partners, a tiny overfit, and Where2comm's confidence-selected cells. Real libtorch
// modules on the small synthetic grid (synthetic.hpp).
#include <gtest/gtest.h>

#include <filesystem>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/trainer.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "fusion_baselines.hpp"
#include "losses.hpp"
#include "model_impl.hpp"
#include "ops.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;
using coopsim::core_model::synth::car;
using coopsim::core_model::synth::small_config;

namespace {

std::string tmp_dir(const std::string& name) {
  return coopsim::test_support::fresh_dir("fusion_baselines", name);
}

// Where2comm at threshold 0 sends every valid cell: an untrained head's confidence sits
// at the focal prior (~0.01), right at the paper's threshold, so a test could send none.
CoreConfig config_for(Method m) {
  CoreConfig c = small_config(m);
  if (m == Method::kWhere2comm) c.compression.confidence_threshold = 0.0;
  return c;
}

class FusionBaseline : public ::testing::TestWithParam<Method> {};

std::string param_name(const ::testing::TestParamInfo<Method>& info) {
  return method_name(info.param);
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(Methods, FusionBaseline,
                         ::testing::Values(Method::kAttFuse, Method::kV2VNet, Method::kDiscoNet,
                                           Method::kWhere2comm),
                         param_name);

TEST_P(FusionBaseline, FusedFeaturesHaveTheEgoShapeForZeroToFourPartners) {
  CoreModel model(config_for(GetParam()));
  CoreNet& net = model.impl().net;
  ASSERT_TRUE(net->sends_features());
  torch::NoGradGuard g;
  const torch::Tensor ego = torch::rand({1, 16, 32, 32});
  for (int J = 0; J <= 4; ++J) {
    const torch::Tensor partners = torch::rand({J, 16, 32, 32});
    const torch::Tensor valid = (torch::rand({J, 1, 32, 32}) > 0.3).to(torch::kFloat32);
    EXPECT_EQ(net->fuse(ego, partners, valid).sizes(), ego.sizes()) << J << " partners";
    EXPECT_EQ(net->fuse(ego, partners).sizes(), ego.sizes()) << J << " partners";
  }
}

TEST_P(FusionBaseline, GradientsReachEveryTrainableParameter) {
  CoreModel model(config_for(GetParam()));
  CoreModel::Impl& m = model.impl();
  m.net->train();
  const TrainingSample s =
      synth::scene_sample({car(3, 1, 0.2), car(-6, -4, 1.6)}, m.config.bev.grid, 9);
  const PreparedSample p = prepare_sample(m, s);
  ASSERT_EQ(p.bev_partners.size(0), 1);
  const LossTerms l = forward_loss(m, p, 1.0);
  l.total.backward();
  int checked = 0;
  for (const auto& kv : m.net->named_parameters()) {
    ASSERT_TRUE(kv.value().grad().defined()) << kv.key();
    EXPECT_GT(kv.value().grad().abs().sum().item<double>(), 0.0) << kv.key();
    ++checked;
  }
  EXPECT_GT(checked, 30);
}

TEST_P(FusionBaseline, WithZeroPartnersItIsTheSingleAgentPathBitForBit) {
  const CoreConfig c = config_for(GetParam());
  CoreModel model(c);
  const std::string dir = tmp_dir("single_" + method_name(c.method));
  model.save(dir + "/m.pt");
  CoreConfig none_config = c;
  none_config.method = Method::kNone;
  CoreModel single(none_config);
  // none gets this method's encoder and heads: the same network minus the fusion.
  EXPECT_GT(single.init_from(dir + "/m.pt"), 20u);
  const TrainingSample s = synth::scene_sample({car(3, 1, 0.2), car(-6, -4, 1.6)}, c.bev.grid, 4);
  const Perception a = model.fuse(model.encode(s.ego_cloud, s.ego_pose), {});
  const Perception b = single.fuse(single.encode(s.ego_cloud, s.ego_pose), {});
  EXPECT_EQ(a.seg_labels, b.seg_labels);
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (size_t i = 0; i < a.boxes.size(); ++i) {
    EXPECT_EQ(a.boxes[i].x_m, b.boxes[i].x_m);
    EXPECT_EQ(a.boxes[i].score, b.boxes[i].score);
  }
  // A partner without data anywhere (validity 0) changes nothing either.
  torch::NoGradGuard g;
  CoreNet& net = model.impl().net;
  const torch::Tensor ego = torch::rand({1, 16, 32, 32});
  EXPECT_TRUE(torch::equal(net->fuse(ego, torch::zeros({0, 16, 32, 32})), ego));
  const torch::Tensor fused =
      net->fuse(ego, torch::zeros({2, 16, 32, 32}), torch::zeros({2, 1, 32, 32}));
  EXPECT_LT((fused - ego).abs().max().item<float>(), 1e-6f);
  // ... while a partner with data does (the module is not the identity).
  EXPECT_GT((net->fuse(ego, torch::rand({1, 16, 32, 32}), torch::ones({1, 1, 32, 32})) - ego)
                .abs()
                .max()
                .item<float>(),
            1e-4f);
}

TEST_P(FusionBaseline, OverfitsAHandfulOfFrames) {
  CoreConfig c = config_for(GetParam());
  c.train.epochs = 60;
  c.train.patience = 60;
  c.train.warmup_steps = 0;
  c.train.min_lr_ratio = 1.0;
  c.train.weight_decay = 0.0;
  c.train.augment = false;
  c.train.out_dir = tmp_dir("overfit_" + method_name(c.method));
  const BevGrid& g = c.bev.grid;
  std::vector<TrainingSample> v;
  v.push_back(synth::scene_sample({car(3, 1, 0.0), car(-6, -2, kPi / 2)}, g, 1));
  v.push_back(synth::scene_sample({car(-2, 2, 0.3), car(7, -1, 0.0)}, g, 2));
  v.push_back(synth::scene_sample({car(0, -3, kPi / 2), car(5, 6, 0.1)}, g, 3));
  const VectorSampleSource set(v);
  if (c.method == Method::kDiscoNet) {  // DiscoNet's early-fusion teacher is trained first
    CoreConfig t = c;
    t.method = Method::kEarly;
    t.train.epochs = t.train.patience = 30;
    t.train.out_dir = c.train.out_dir + "/teacher";
    CoreModel teacher(t);
    train(teacher, set, set, t.train);
    teacher.save(c.train.out_dir + "/teacher.pt");
    c.train.distill_from = c.train.out_dir + "/teacher.pt";
  }
  CoreModel model(c);
  const TrainResult r = train(model, set, set, c.train);
  ASSERT_EQ(r.history.size(), 60u);
  const EpochRecord &first = r.history.front(), &last = r.history.back();
  EXPECT_LT(last.train_cls, 0.2 * first.train_cls) << first.train_cls << " -> " << last.train_cls;
  EXPECT_LT(last.train_seg, 0.3 * first.train_seg) << first.train_seg << " -> " << last.train_seg;
}

TEST(FusionBaselines, DiscoNetRefusesToTrainWithoutAnEarlyTeacher) {
  CoreConfig c = small_config(Method::kDiscoNet);
  c.train.epochs = 1;
  c.train.out_dir = tmp_dir("disconet_no_teacher");
  const VectorSampleSource set({synth::scene_sample({car(3, 1, 0.0)}, c.bev.grid, 1)});
  CoreModel model(c);
  try {
    train(model, set, set, c.train);
    FAIL() << "trained without a teacher";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--distill-from"), std::string::npos) << e.what();
  }
}

TEST(FusionBaselines, AttentionWeighsOnlyThePartnersPresentAtACell) {
  torch::NoGradGuard g;
  const torch::Tensor ego = torch::rand({1, 16, 8, 8});
  // A copy of the ego is attended like the ego itself: the output is the ego.
  EXPECT_LT((per_cell_attention(ego, ego.clone(), {}) - ego).abs().max().item<float>(), 1e-6f);
  // A partner present on the left half only: the right half is the ego's, exactly.
  const torch::Tensor partner = torch::rand({1, 16, 8, 8});
  torch::Tensor valid = torch::zeros({1, 1, 8, 8});
  valid.narrow(3, 0, 4).fill_(1.0);
  const torch::Tensor out = per_cell_attention(ego, partner, valid);
  EXPECT_TRUE(torch::equal(out.narrow(3, 4, 4), ego.narrow(3, 4, 4)));
  // ... and on the left a convex mix of the two, by the softmax of their dot products.
  const torch::Tensor s_ego = (ego * ego).sum(1, true) / 4.0,
                      s_p = (partner * ego).sum(1, true) / 4.0;
  const torch::Tensor w_ego = torch::sigmoid(s_ego - s_p);
  const torch::Tensor expect = w_ego * ego + (1 - w_ego) * partner;
  EXPECT_LT((out - expect).narrow(3, 0, 4).abs().max().item<float>(), 1e-5f);
}

TEST(FusionBaselines, Where2commSendsTheConfidentValidCellsAndFewerAsTheThresholdRises) {
  CoreConfig c = small_config(Method::kWhere2comm);
  const TrainingSample s = synth::scene_sample({car(3, 1, 0.2), car(-6, -4, 1.6)}, c.bev.grid, 5);
  std::vector<std::size_t> sent;
  double previous_bytes = 1e30;
  for (double t : {0.0, 0.005, 0.01, 0.02, 1.0}) {
    c.compression.confidence_threshold = t;
    CoreModel model(c);  // the same seed: the same weights for every threshold
    const Encoded e = model.encode(s.ego_cloud, s.ego_pose, 3, 7);
    // The message is exactly the valid cells at or above the threshold.
    CoreModel::Impl& m = model.impl();
    torch::NoGradGuard g;
    const torch::Tensor bev = to_tensor(voxelize(s.ego_cloud, c.bev));
    const torch::Tensor feats = m.net->encoder->forward(bev);
    const torch::Tensor conf = m.net->message_confidence(feats, c.net.compressor_stride)[0];
    const int stride = c.net.feature_stride() * c.net.compressor_stride;
    const torch::Tensor valid = valid_cells(bev, stride)[0];
    const torch::Tensor expect = confidence_cells(conf, t, valid);
    ASSERT_EQ(e.message.points(), static_cast<std::size_t>(expect.numel())) << "threshold " << t;
    for (int64_t k = 0; k < expect.numel(); ++k) {
      const int64_t cell = expect[k].item<int64_t>();
      EXPECT_EQ(e.message.cell_indices[k], cell);
      EXPECT_GE(conf.flatten()[cell].item<float>(), t);
      EXPECT_GT(valid.flatten()[cell].item<float>(), 0.5f);
    }
    sent.push_back(e.message.points());
    EXPECT_LE(static_cast<double>(e.message.points()), previous_bytes);
    previous_bytes = static_cast<double>(e.message.points());
  }
  EXPECT_EQ(sent.front(),
            static_cast<std::size_t>(valid_cells(to_tensor(voxelize(s.ego_cloud, c.bev)),
                                                 c.net.feature_stride() * c.net.compressor_stride)
                                         .sum()
                                         .item<float>()));
  EXPECT_EQ(sent.back(), 0u);  // nothing is that sure: nothing is sent
}
