#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "checkpoint.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "model_impl.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;
using coopsim::core_model::synth::car;
using coopsim::core_model::synth::small_config;

namespace {
// Copies every parameter and buffer of `from` that `to` has under the same name.
void copy_shared_weights(CoreModel& from, CoreModel& to) {
  torch::NoGradGuard g;
  auto src = from.impl().net->named_parameters();
  for (auto& kv : to.impl().net->named_parameters()) kv.value().copy_(*src.find(kv.key()));
  auto srcb = from.impl().net->named_buffers();
  for (auto& kv : to.impl().net->named_buffers()) kv.value().copy_(*srcb.find(kv.key()));
}
const std::vector<BevBox> kScene = {car(3, 1, 0.2), car(-6, -4, 1.6), car(8, -7, -0.4)};
}  // namespace

TEST(Model, CoreWithZeroPartnersEqualsTheSingleAgentPath) {
  CoreModel core(small_config(Method::kCore));
  CoreModel single(small_config(Method::kNone));
  copy_shared_weights(core, single);
  const PointCloud cloud = synth::scene_cloud(kScene, 4);
  const Encoded a = core.encode(cloud, Pose{});
  const Encoded b = single.encode(cloud, Pose{});
  EXPECT_TRUE(torch::equal(a.features->features, b.features->features));
  // Make the untrained head fire so that the comparison covers real boxes.
  torch::NoGradGuard g;
  for (CoreModel* m : {&core, &single}) m->impl().net->det->cls->bias.fill_(0.5);
  const Perception pa = core.fuse(a, {}), pb = single.fuse(b, {});
  EXPECT_EQ(pa.partners_used, 0);
  ASSERT_GT(pa.boxes.size(), 0u);
  ASSERT_EQ(pa.boxes.size(), pb.boxes.size());
  for (size_t i = 0; i < pa.boxes.size(); ++i) {
    EXPECT_EQ(pa.boxes[i].x_m, pb.boxes[i].x_m);
    EXPECT_EQ(pa.boxes[i].score, pb.boxes[i].score);
  }
  EXPECT_EQ(pa.seg_labels, pb.seg_labels);
  EXPECT_EQ(b.message.points(), 0u);  // `none` sends no features
}

TEST(Model, MessagesCarryTheConfiguredRatioAndFuse) {
  CoreModel model(small_config(Method::kCore));
  Pose partner_pose;
  partner_pose.x_m = 6.0;
  const Encoded ego = model.encode(synth::scene_cloud(kScene, 1), Pose{}, 1, 10);
  const Encoded partner = model.encode(synth::scene_cloud(kScene, 2), partner_pose, 2, 10);
  const SparseMessage& m = partner.message;
  // 16 x 16 message grid, every cell hit by the ground points: top K = round(0.9 * 256)
  // = 230, then R: round(0.9 * 230) = 207.
  EXPECT_EQ(m.rows, 16);
  EXPECT_EQ(m.channels, 8);
  EXPECT_EQ(m.points(), 207u);
  EXPECT_FLOAT_EQ(m.ratio, 207.0f / 256.0f);
  EXPECT_FLOAT_EQ(m.cell_m, 1.6f);
  EXPECT_EQ(m.sender_id, 2u);
  EXPECT_EQ(m.quant, WireQuant::kInt8);  // the default wire form
  EXPECT_EQ(m.values_int8.size(), 207u * 8);
  EXPECT_EQ(m.channel_scale.size(), 8u);
  const SparseMessage received = m;
  const Perception p = model.fuse(ego, {received, received});
  EXPECT_EQ(p.partners_used, 2);
  EXPECT_EQ(p.seg_labels.size(), 64u * 64u);
  EXPECT_GE(p.timings.decompress_warp_ms, 0.0);
  EXPECT_GT(p.timings.total_ms(), 0.0);
  // A message from a model with another grid is refused, not misread.
  SparseMessage wrong = received;
  wrong.rows = 32;
  EXPECT_THROW(model.fuse(ego, {wrong}), Error);
}

// The uniform draw of message cells is a function of (seed, sender, step) only: agents
// encoding in parallel threads once shared torch's global generator, so a run with two
// threads did not repeat itself (seen: three default runs, three AP@0.7 values).
TEST(Model, MessageCellsDoNotDependOnTheGlobalRandomStream) {
  CoreModel model(small_config(Method::kCore));
  const PointCloud cloud = synth::scene_cloud(kScene, 2);
  torch::manual_seed(1);
  const SparseMessage a = model.encode(cloud, Pose{}, 2, 10).message;
  torch::manual_seed(2);
  (void)torch::rand({7});
  const SparseMessage b = model.encode(cloud, Pose{}, 2, 10).message;
  ASSERT_LT(a.points(), 256u);  // the uniform draw is in use (ratio < 1)
  EXPECT_EQ(a.cell_indices, b.cell_indices);
  EXPECT_EQ(a.values_int8, b.values_int8);
  EXPECT_EQ(a.channel_scale, b.channel_scale);
  EXPECT_NE(model.encode(cloud, Pose{}, 2, 11).message.cell_indices, a.cell_indices);
}

TEST(Model, SpatialRatioSweepSendsTheMatchingCellCount) {
  for (double r : {1.0, 0.8, 0.6, 0.4, 0.2, 0.1}) {
    CoreConfig c = small_config(Method::kCore);
    c.set_spatial_ratio(r);
    CoreModel model(c);
    const SparseMessage m = model.encode(synth::scene_cloud(kScene, 1), Pose{}).message;
    const long k = std::lround(std::sqrt(r) * 256);  // 16 x 16 message grid
    EXPECT_EQ(static_cast<long>(m.points()), std::max(1L, std::lround(std::sqrt(r) * k))) << r;
  }
}

TEST(Model, SegmentationResamplesOntoARequestedGrid) {
  CoreModel model(small_config(Method::kNone));
  const Encoded e = model.encode(synth::scene_cloud(kScene, 1), Pose{});
  const Perception base = model.fuse(e, {});
  const BevGrid same = BevGrid::square(25.6, 64);
  EXPECT_EQ(model.fuse(e, {}, &same).seg_labels, base.seg_labels);
  const BevGrid wide = BevGrid::square(100.0, 256);
  const Perception w = model.fuse(e, {}, &wide);
  ASSERT_EQ(w.seg_labels.size(), 256u * 256u);
  EXPECT_EQ(w.seg_labels[0], kSegBackground);  // far outside the 25.6 m input: background
  EXPECT_EQ(w.mask(SegClass::kVehicle).size(), w.seg_labels.size());
}

TEST(Model, EarlyFusionEncodesTheMergedCloud) {
  CoreModel model(small_config(Method::kEarly));
  const PointCloud a = synth::scene_cloud(kScene, 1), b = synth::scene_cloud(kScene, 2);
  Pose pb;
  pb.x_m = 2.0;
  const Encoded early = model.encode_early(a, Pose{}, {{&b, pb}});
  const Encoded merged = model.encode(merge_clouds(a, Pose{}, {{&b, pb}}), Pose{});
  EXPECT_TRUE(torch::equal(early.features->features, merged.features->features));
}

TEST(Model, LateFusionProjectsPartnerBoxesAndSuppressesDuplicates) {
  DetectionConfig d;
  Pose ego, partner;
  partner.x_m = 10.0;
  partner.yaw_rad = kPi / 2;
  BevBox seen = car(2.0, 0.0, 0.0);  // 2 m ahead of the partner = ego (10, 2), yaw 90 deg
  seen.score = 0.8;
  BevBox own = car(10.0, 2.0, kPi / 2);
  own.score = 0.9;
  BevBox other = car(-5, 0, 0);
  other.score = 0.5;
  const auto out = late_fuse(ego, {own}, {{partner, {seen, other}}}, d);
  ASSERT_EQ(out.size(), 2u);  // `seen` duplicates `own`
  EXPECT_DOUBLE_EQ(out[0].score, 0.9);
  EXPECT_NEAR(out[1].x_m, 10.0, 1e-9);  // partner's (-5, 0) -> ego (10, -5)
  EXPECT_NEAR(out[1].y_m, -5.0, 1e-9);
  EXPECT_NEAR(out[1].yaw_rad, kPi / 2, 1e-9);
  const auto only = late_fuse(ego, {}, {{partner, {seen}}}, d);
  ASSERT_EQ(only.size(), 1u);
  EXPECT_NEAR(only[0].x_m, 10.0, 1e-9);
  EXPECT_NEAR(only[0].y_m, 2.0, 1e-9);
}

TEST(Model, CheckpointRoundTripAndRefusal) {
  const std::string dir = test_support::fresh_dir("core_model", "checkpoint_round_trip");
  const std::string path = dir + "/ckpt.pt";
  CoreConfig c = small_config(Method::kCore);
  CoreModel a(c);
  c.seed = 77;  // different init
  CoreModel b(c);
  const PointCloud cloud = synth::scene_cloud(kScene, 1);
  EXPECT_FALSE(torch::equal(a.encode(cloud, Pose{}).features->features,
                            b.encode(cloud, Pose{}).features->features));
  a.save(path);
  b.load(path);
  EXPECT_TRUE(torch::equal(a.encode(cloud, Pose{}).features->features,
                           b.encode(cloud, Pose{}).features->features));

  CoreConfig wider = small_config(Method::kCore);
  wider.net.feature_channels = 24;
  CoreModel w(wider);
  try {
    w.load(path);
    FAIL() << "a checkpoint of another width was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("feature_channels"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  CoreModel other(small_config(Method::kFCooper));
  EXPECT_THROW(other.load(path), Error);
  EXPECT_THROW(a.load(dir + "/missing.pt"), Error);

  // late runs none's single-agent network: a none checkpoint loads into late (and back),
  // while a fusion method's checkpoint still does not.
  CoreModel single(small_config(Method::kNone));
  single.save(path);
  CoreModel late(small_config(Method::kLate));
  late.load(path);
  // none/late have no message modules: the message settings do not decide the fit.
  CoreConfig other_message = small_config(Method::kNone);
  other_message.net.compressor_stride = 1;
  other_message.net.message_channels = 4;
  CoreModel none_other(other_message);
  none_other.load(path);
  EXPECT_TRUE(torch::equal(single.encode(cloud, Pose{}).features->features,
                           late.encode(cloud, Pose{}).features->features));
  late.save(path);
  single.load(path);
  EXPECT_THROW(other.load(path), Error);
}

// A warm start copies what fits: none's encoder (and heads) into core, nothing on
// another grid or width.
TEST(Model, InitFromCopiesTheSharedTensorsOnly) {
  const std::string dir = test_support::fresh_dir("core_model", "init_from");
  const std::string path = dir + "/none.pt";
  CoreConfig nc = small_config(Method::kNone);
  nc.seed = 5;
  CoreModel single(nc);
  single.save(path);
  CoreModel core(small_config(Method::kCore));
  const PointCloud cloud = synth::scene_cloud(kScene, 1);
  EXPECT_FALSE(torch::equal(single.encode(cloud, Pose{}).features->features,
                            core.encode(cloud, Pose{}).features->features));
  const std::size_t copied = core.init_from(path);
  EXPECT_GT(copied, 10u);
  EXPECT_TRUE(torch::equal(single.encode(cloud, Pose{}).features->features,
                           core.encode(cloud, Pose{}).features->features));
  // core has tensors none lacks (compressor, collaboration, reconstruction): a core
  // checkpoint into a fresh core copies strictly more.
  core.save(dir + "/core.pt");
  CoreModel core2(small_config(Method::kCore));
  EXPECT_GT(core2.init_from(dir + "/core.pt"), copied);

  // The method's own modules may differ in shape (another message width and stride):
  // the shared encoder and heads still fit.
  CoreConfig other_message = small_config(Method::kCore);
  other_message.net.message_channels = 8;
  other_message.net.compressor_stride = 1;
  CoreModel om(other_message);
  EXPECT_EQ(om.init_from(path), copied);

  CoreConfig wider = small_config(Method::kCore);
  wider.net.feature_channels = 24;
  CoreModel w(wider);
  EXPECT_THROW(w.init_from(path), Error);
  EXPECT_THROW(w.init_from(dir + "/missing.pt"), Error);
  std::filesystem::remove_all(dir);
}

// The shipped checkpoints predate the anchors_per_cell key (one car size): they load into
// the default config and warm-start it (a fine-tune of the shipped core.pt), every tensor.
TEST(Model, ShippedCheckpointsWithoutTheAnchorKeyLoadAndWarmStart) {
  const std::string path = std::string(COOPSIM_SOURCE_DIR) + "/weights/core.pt";
  CoreConfig c;
  c.method = Method::kCore;
  CoreModel loaded(c);
  loaded.load(path);
  CoreModel warm(c);
  std::vector<std::string> copied;
  EXPECT_GT(init_from_checkpoint(warm.impl(), path, &copied), 0u);
  EXPECT_EQ(copied.size(), warm.impl().net->parameters().size());
  c.detection.anchor_sizes.push_back({12.0, 2.5, 3.2, -0.3});  // 4 anchors a cell: no fit
  CoreModel four(c);
  EXPECT_THROW(four.load(path), Error);
  EXPECT_THROW(four.init_from(path), Error);
}

// The default int8 message carries what the fp16 one does within half a quantization
// step per channel (s_c / 2, s_c = max |v_c| / 127), on the model's own features.
TEST(Model, Int8MessageIsWithinHalfAStepOfTheFp16One) {
  CoreConfig c = small_config(Method::kCore);
  c.compression.quant = WireQuant::kFp16;
  CoreModel half(c);
  c.compression.quant = WireQuant::kInt8;
  CoreModel int8(c);  // same seed: same weights
  const PointCloud cloud = synth::scene_cloud(kScene, 3);
  const SparseMessage a = half.encode(cloud, Pose{}, 2, 7).message;
  const SparseMessage b = int8.encode(cloud, Pose{}, 2, 7).message;
  ASSERT_EQ(a.cell_indices, b.cell_indices);
  ASSERT_EQ(b.values_int8.size(), a.values_fp16.size());
  const std::vector<float> va = a.values(), vb = b.values();
  for (size_t i = 0; i < va.size(); ++i) {
    const float step = b.channel_scale[i % b.channels];
    EXPECT_LE(std::fabs(va[i] - vb[i]), 0.5f * step + std::fabs(va[i]) * 1e-3f + 1e-6f) << i;
  }
}
