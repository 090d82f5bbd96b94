// Empty cells are never sent, and the receiver's validity mask makes every cell it got
// nothing for exactly zero after the warp and the decompression, so no fusion method is
// floored by the decompressor's relu(BN(0)). The decompressor's BN biases are set to
// what a trained net has (non-zero): with an untrained net relu(BN(0)) is 0 already
// and these tests could not fail.
#include <gtest/gtest.h>

#include "coopsim/core_model/bev.hpp"
#include "model_impl.hpp"
#include "ops.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;
using coopsim::core_model::synth::small_config;

namespace {

void floor_the_decompressor(CoreModel& m) {
  torch::NoGradGuard g;
  m.impl().net->decompressor->up->bn->bias.fill_(0.3);
  m.impl().net->decompressor->expand_bn->bias.fill_(0.5);
}

// Ground points in x in [x_from_m, 12.7] only: the message cells left of x_from_m are empty.
PointCloud half_ground(double x_from_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> x(x_from_m, 12.7), y(-12.7, 12.7);
  PointCloud pc;
  for (int i = 0; i < 2000; ++i)
    pc.push_back(static_cast<float>(x(rng)), static_cast<float>(y(rng)), -1.9f, 0.5f,
                 SemanticLabel::kRoad, kNoInstance, 0);
  return pc;
}

// Message cells (stride s over the BEV) with a point, counted from the BEV by hand.
std::vector<bool> occupied_cells(const BevImage& bev, int s) {
  const int rows = bev.rows / s, cols = bev.cols / s;
  std::vector<bool> out(static_cast<size_t>(rows) * cols, false);
  for (int r = 0; r < bev.rows; ++r)
    for (int c = 0; c < bev.cols; ++c)
      if (bev.at(bev.channels - 1, r, c) > 0) out[(r / s) * cols + c / s] = true;
  return out;
}

}  // namespace

TEST(ValidityMask, CellsWithoutPointsAreNeverSent) {
  const CoreConfig c = small_config(Method::kCore);  // 16 x 16 message cells of 1.6 m
  CoreModel model(c);
  const PointCloud cloud = half_ground(0.1, 3);
  const std::vector<bool> occupied = occupied_cells(voxelize(cloud, c.bev), 4);
  const long valid = std::count(occupied.begin(), occupied.end(), true);
  ASSERT_EQ(valid, 16 * 8);  // the right half: columns 8..15
  const SparseMessage m = model.encode(cloud, Pose{}, 2, 5).message;
  // K x R of the valid cells: round(0.9 * round(0.9 * 128)) = round(0.9 * 115) = 104.
  EXPECT_EQ(m.points(), 104u);
  EXPECT_FLOAT_EQ(m.ratio, 104.0f / 256.0f);  // fraction of the whole grid sent
  for (std::uint32_t k : m.cell_indices) EXPECT_TRUE(occupied[k]) << k;
  // An agent that saw nothing sends no cell, and its message is still valid.
  const SparseMessage none = model.encode(PointCloud{}, Pose{}, 3, 5).message;
  EXPECT_EQ(none.points(), 0u);
  EXPECT_EQ(none.ratio, 0.0f);
  EXPECT_NO_THROW(none.validate("empty message"));
}

TEST(ValidityMask, TrainingSelectsAmongValidCellsToo) {
  CompressionConfig c;  // 0.9 x 0.9
  const torch::Tensor msgs = torch::rand({2, 4, 16, 16});
  torch::Tensor valid = torch::zeros({2, 1, 16, 16});
  valid.narrow(3, 0, 4).fill_(1.0);  // partner 0: 64 valid cells; partner 1: none
  valid[1].zero_();
  const torch::Tensor sel = selection_mask(msgs, c, valid);
  EXPECT_EQ(sel[0].sum().item<float>(), 52.0f);  // round(0.9 * round(0.9 * 64)) = 52
  EXPECT_EQ(sel[1].sum().item<float>(), 0.0f);
  EXPECT_EQ((sel * (1 - valid)).sum().item<float>(), 0.0f);  // nothing outside `valid`
  // valid_cells: a message cell is valid when any of its BEV cells has a point.
  torch::Tensor bev = torch::zeros({1, 11, 8, 8});
  bev[0][10][5][2] = 0.2f;  // one point in BEV cell (5, 2): message cell (2, 1) at stride 2
  const torch::Tensor v = valid_cells(bev, 2);
  EXPECT_EQ(v.sizes(), (std::vector<int64_t>{1, 1, 4, 4}));
  EXPECT_EQ(v.sum().item<float>(), 1.0f);
  EXPECT_EQ(v[0][0][2][1].item<float>(), 1.0f);
}

TEST(ValidityMask, UnsentAndOutOfViewCellsAreExactlyZeroAfterWarpAndDecompression) {
  CoreModel model(small_config(Method::kCore));
  floor_the_decompressor(model);
  CoreModel::Impl& m = model.impl();
  torch::NoGradGuard g;
  torch::manual_seed(4);
  const torch::Tensor grid = torch::rand({1, 8, 16, 16});
  const torch::Tensor sent = (torch::rand({1, 1, 16, 16}) > 0.5).to(torch::kFloat32);
  Pose p;
  const auto r = m.receive(grid * sent, sent, {relative_pose(p, p)});
  // Message cell (i, j) is feature cells (2i..2i+1, 2j..2j+1) at compressor stride 2.
  const torch::Tensor unsent = (1 - sent).repeat_interleave(2, 2).repeat_interleave(2, 3);
  ASSERT_GT(unsent.sum().item<float>(), 0.0f);
  EXPECT_EQ((r.features * unsent).abs().max().item<float>(), 0.0f);
  EXPECT_EQ(r.valid.masked_select(unsent > 0.5).abs().max().item<float>(), 0.0f);
  EXPECT_GT(r.valid.masked_select(unsent < 0.5).min().item<float>(), 0.999f);
  // Without the mask (every cell "sent") the same zeros come out as the learnt floor.
  const torch::Tensor ones = torch::ones({1, 1, 16, 16});
  const auto floored = m.receive(grid * sent, ones, {relative_pose(p, p)});
  const torch::Tensor at_unsent =
      floored.features.masked_select(unsent.expand_as(floored.features) > 0.5);
  EXPECT_GT(at_unsent.max().item<float>(), 0.0f);
  // A partner 3 message cells (4.8 m) ahead sees nothing of the ego's first 3 message
  // columns (6 feature columns; warp_test: partner cell c lies at ego cell c + 3).
  Pose ahead;
  ahead.x_m = 4.8;
  const auto w = m.receive(grid, ones, {relative_pose(p, ahead)});
  EXPECT_EQ(w.features.narrow(3, 0, 6).abs().max().item<float>(), 0.0f);
  EXPECT_EQ(w.valid.narrow(3, 0, 6).abs().max().item<float>(), 0.0f);
  EXPECT_GT(w.valid.narrow(3, 6, 32 - 6).min().item<float>(), 0.999f);
}

// A partner that sent nothing leaves the ego's perception exactly as without it: under
// F-Cooper's max and under CORE's attentive collaboration.
TEST(ValidityMask, AnEmptyPartnerChangesNoFusion) {
  for (Method method : {Method::kFCooper, Method::kCore}) {
    CoreModel model(small_config(method));
    floor_the_decompressor(model);
    torch::NoGradGuard g;
    model.impl().net->det->cls->bias.fill_(0.5);  // real boxes to compare
    const Encoded ego = model.encode(synth::scene_cloud({synth::car(3, 1, 0.2)}, 1), Pose{}, 1, 4);
    Pose away;
    away.x_m = 2.0;
    const SparseMessage empty = model.encode(PointCloud{}, away, 2, 4).message;
    ASSERT_EQ(empty.points(), 0u);
    const Perception alone = model.fuse(ego, {});
    const Perception with = model.fuse(ego, {empty});
    EXPECT_EQ(with.partners_used, 1);
    ASSERT_GT(alone.boxes.size(), 0u);
    ASSERT_EQ(with.boxes.size(), alone.boxes.size()) << method_name(method);
    for (size_t i = 0; i < alone.boxes.size(); ++i) {
      EXPECT_EQ(with.boxes[i].x_m, alone.boxes[i].x_m);
      EXPECT_EQ(with.boxes[i].score, alone.boxes[i].score);
    }
    EXPECT_EQ(with.seg_labels, alone.seg_labels) << method_name(method);
    // The fused tensors, and what they were before the mask (the floor wins the max).
    CoreModel::Impl& m = model.impl();
    const torch::Tensor feats = ego.features->features;
    const torch::Tensor zeros = torch::zeros({1, 8, 16, 16});
    Pose p;
    const auto r = m.receive(zeros, zeros, {relative_pose(p, away)});
    EXPECT_TRUE(torch::equal(m.net->fuse(feats, r.features, r.valid), feats));
    const torch::Tensor unmasked = m.net->decompressor->forward(zeros);
    EXPECT_FALSE(torch::equal(m.net->fuse(feats, unmasked), feats)) << method_name(method);
  }
}

TEST(ValidityMask, CollaborationAveragesOverThePartnersPresent) {
  CoreModel model(small_config(Method::kCore));
  Collaboration& col = model.impl().net->collab;
  torch::NoGradGuard g;
  torch::manual_seed(8);
  const torch::Tensor ego = torch::rand({1, 16, 32, 32});
  const torch::Tensor a = torch::rand({1, 16, 32, 32}), b = torch::rand({1, 16, 32, 32});
  const torch::Tensor both = torch::cat({a, b}, 0);
  // b has data in the left half only: there the average of a and b, elsewhere a alone.
  torch::Tensor valid = torch::ones({2, 1, 32, 32});
  valid[1].narrow(2, 16, 16).zero_();
  const torch::Tensor got = col->forward(ego, both, valid);
  const torch::Tensor mean = col->forward(ego, both);
  const torch::Tensor only_a = col->forward(ego, a);
  EXPECT_TRUE(torch::allclose(got.narrow(3, 0, 16), mean.narrow(3, 0, 16), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(got.narrow(3, 16, 16), only_a.narrow(3, 16, 16), 1e-5, 1e-6));
  EXPECT_FALSE(torch::allclose(mean.narrow(3, 16, 16), only_a.narrow(3, 16, 16), 1e-5, 1e-6));
  // No partner present anywhere: the ego features, bit for bit.
  EXPECT_TRUE(torch::equal(col->forward(ego, both, torch::zeros({2, 1, 32, 32})), ego));
}
