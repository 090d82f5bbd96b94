// The sparse inference path (sparse_fusion.hpp) against the dense formulation it
// replaces at inference (receive() + CoreNet::fuse, which the trainer still uses): same
// masks bit for bit, same features and head logits at float rounding level, with the
// shipped weights and for every method that sends features.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coopsim/core_model/model.hpp"
#include "model_impl.hpp"
#include "ops.hpp"
#include "sparse_fusion.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {

double max_abs_diff(const torch::Tensor& a, const torch::Tensor& b) {
  return (a - b).abs().max().item<double>();
}

Pose pose(double x, double y, double yaw) {
  Pose p;
  p.x_m = x, p.y_m = y, p.yaw_rad = yaw;
  return p;
}

// An ego and five partners over the default 102.4 m grid: cars on a road, ground
// everywhere; partner yaws arbitrary, an exact 90 degrees, one partner far enough to
// overlap little, one with no points (an empty message).
struct Scene {
  PointCloud ego;
  std::vector<PointCloud> clouds;
  std::vector<Pose> poses;
};

Scene town(double extent_m) {
  const std::vector<BevBox> cars = {synth::car(8, 2, 0.1),   synth::car(-15, -3, 0.0),
                                    synth::car(25, 6, 1.57), synth::car(-30, 10, 3.0),
                                    synth::car(3, -9, -0.4), synth::car(40, -20, 0.7)};
  Scene s;
  s.ego = synth::scene_cloud(cars, 11, extent_m, 12000, 400);
  const std::vector<Pose> poses = {pose(12, 3, 0.3), pose(-20, 5, kPi / 2), pose(30, -12, -2.1),
                                   pose(75, 10, kPi), pose(-8, -6, 0.05)};
  for (size_t j = 0; j < poses.size(); ++j) {
    s.poses.push_back(poses[j]);
    // Each partner sees the same world cars from its own pose.
    std::vector<BevBox> seen;
    const double c = std::cos(poses[j].yaw_rad), sn = std::sin(poses[j].yaw_rad);
    for (BevBox b : cars) {
      const double dx = b.x_m - poses[j].x_m, dy = b.y_m - poses[j].y_m;
      b.x_m = c * dx + sn * dy, b.y_m = -sn * dx + c * dy, b.yaw_rad -= poses[j].yaw_rad;
      seen.push_back(b);
    }
    s.clouds.push_back(j + 1 == poses.size()
                           ? PointCloud{}
                           : synth::scene_cloud(seen, 20 + j, extent_m, 9000, 400));
  }
  return s;
}

struct Outputs {
  torch::Tensor fused, cls, reg, seg;
};

Outputs run(CoreModel& model, const Scene& s, bool dense) {
  CoreModel::Impl& m = model.impl();
  m.dense_fusion = dense;
  torch::NoGradGuard no_grad;
  const Encoded e = model.encode(s.ego, Pose{}, 0, 5);
  std::vector<SparseMessage> msgs;
  for (size_t j = 0; j < s.clouds.size(); ++j)
    msgs.push_back(
        model.encode(s.clouds[j], s.poses[j], static_cast<std::uint32_t>(j + 1), 5).message);
  EXPECT_EQ(msgs.back().points(), 0u);  // the empty partner
  Outputs o;
  o.fused = m.fuse_partners(e.features->features, e.features->pose, msgs);
  const Heads h = m.heads(o.fused, false);
  o.cls = h.cls, o.reg = h.reg, o.seg = h.seg;
  return o;
}

}  // namespace

TEST(SparseFusion, ShippedCoreWeightsGiveTheDenseLogits) {
  CoreConfig c;  // the main job's config and weights
  c.method = Method::kCore;
  CoreModel model(c);
  model.load(std::string(COOPSIM_SOURCE_DIR) + "/weights/core.pt");
  {
    torch::NoGradGuard inference;  // as in fuse()
    ASSERT_TRUE(sparse_receive_applies(*model.impl().net, c.net.compressor_stride));
  }
  const Scene s = town(102.4);
  const Outputs dense = run(model, s, true), sparse = run(model, s, false);
  const double fused = max_abs_diff(dense.fused, sparse.fused);
  const double cls = max_abs_diff(dense.cls, sparse.cls), reg = max_abs_diff(dense.reg, sparse.reg);
  const double seg = max_abs_diff(dense.seg, sparse.seg);
  std::printf("max |dense - sparse|: fused %.3g, cls logits %.3g, reg %.3g, seg logits %.3g\n",
              fused, cls, reg, seg);
  EXPECT_LT(fused, 1e-4);
  EXPECT_LT(cls, 1e-4);
  EXPECT_LT(reg, 1e-4);
  EXPECT_LT(seg, 1e-4);
  // The partners changed the ego's features (the comparison is not of two no-ops).
  torch::NoGradGuard no_grad;
  const Encoded alone = model.encode(s.ego, Pose{}, 0, 5);
  EXPECT_GT(max_abs_diff(alone.features->features, sparse.fused), 1e-2);
}

TEST(SparseFusion, MaskIsReceivesBitForBitAndFeaturesMatch) {
  CoreConfig c;
  c.method = Method::kCore;
  CoreModel model(c);
  model.load(std::string(COOPSIM_SOURCE_DIR) + "/weights/core.pt");
  CoreModel::Impl& m = model.impl();
  torch::NoGradGuard no_grad;
  const Scene s = town(102.4);
  const int64_t Cm = c.net.message_channels, h = 128, w = 128;
  std::vector<torch::Tensor> grids, sent;
  std::vector<Rigid2> rel;
  for (size_t j = 0; j + 1 < s.clouds.size(); ++j) {
    const SparseMessage msg = model.encode(s.clouds[j], s.poses[j], 1, 0).message;
    const std::vector<float> v = msg.values();
    std::vector<int64_t> idx(msg.cell_indices.begin(), msg.cell_indices.end());
    torch::Tensor g = torch::zeros({Cm, h * w}), mask = torch::zeros({1, h * w});
    const torch::Tensor it =
        torch::from_blob(idx.data(), {static_cast<int64_t>(idx.size())}, torch::kLong);
    g.index_copy_(
        1, it,
        torch::from_blob(const_cast<float*>(v.data()), {static_cast<int64_t>(idx.size()), Cm}).t());
    mask.index_fill_(1, it, 1.0);
    grids.push_back(g.view({Cm, h, w}));
    sent.push_back(mask.view({1, h, w}));
    rel.push_back(relative_pose(Pose{}, s.poses[j]));
  }
  const CoreModel::Impl::Received dense = m.receive(torch::stack(grids), torch::stack(sent), rel);
  const torch::Tensor cell_major = torch::stack(grids).flatten(2).transpose(1, 2).contiguous();
  const SparseReceived sparse =
      receive_sparse(*m.net->decompressor, cell_major, torch::stack(sent), rel, m.message_grid());
  EXPECT_TRUE(torch::equal(dense.valid, sparse.valid));
  EXPECT_LT(max_abs_diff(dense.features, densify(sparse, c.net.feature_channels)), 1e-5);
  // Sparse indeed: each partner's cells are a part of the grid, and all of its data.
  for (const SparsePartner& p : sparse.partners) {
    EXPECT_GT(p.cells.numel(), 0);
    EXPECT_LT(p.cells.numel(), h * w);
  }
}

// The other methods' fusion modules get receive()'s dense maps back from the sparse
// receiver (densify), and core_norecon the sparse collaboration: same fused features.
TEST(SparseFusion, EveryFeatureMethodMatchesTheDenseFormulation) {
  for (const std::string& name : method_names()) {
    const Method method = method_from_name(name);
    if (!sends_features(method)) continue;
    CoreConfig c = synth::small_config(method);
    c.net.compressor_stride = 1;  // the sparse receiver's grid
    CoreModel model(c);
    const Scene s = town(25.6);
    const Outputs dense = run(model, s, true), sparse = run(model, s, false);
    EXPECT_LT(max_abs_diff(dense.fused, sparse.fused), 1e-4) << name;
    EXPECT_LT(max_abs_diff(dense.cls, sparse.cls), 1e-4) << name;
    EXPECT_LT(max_abs_diff(dense.seg, sparse.seg), 1e-4) << name;
  }
}

// A message grid coarser than the features (the paper grid's stride 2) and training
// (BN in train mode, gradients) keep the dense path.
TEST(SparseFusion, StridedMessagesAndTrainingKeepTheDensePath) {
  CoreConfig c = synth::small_config(Method::kCore);  // compressor_stride 2
  CoreModel model(c);
  torch::NoGradGuard no_grad;
  EXPECT_FALSE(sparse_receive_applies(*model.impl().net, c.net.compressor_stride));
  EXPECT_TRUE(sparse_receive_applies(*model.impl().net, 1));
  model.impl().net->train();
  EXPECT_FALSE(sparse_receive_applies(*model.impl().net, 1));
  model.impl().net->eval();
}
