#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "checkpoint.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/core_model/trainer.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic.hpp"
#include "train_schedule.hpp"

using namespace coopsim;
using namespace coopsim::core_model;
using coopsim::core_model::synth::car;

namespace {
std::vector<TrainingSample> frames(const BevGrid& g) {
  std::vector<TrainingSample> v;
  v.push_back(synth::scene_sample({car(3, 1, 0.0), car(-6, -2, kPi / 2)}, g, 1));
  v.push_back(synth::scene_sample({car(-2, 2, 0.3), car(7, -1, 0.0)}, g, 2));
  v.push_back(synth::scene_sample({car(0, -3, kPi / 2), car(5, 6, 0.1)}, g, 3));
  v.push_back(synth::scene_sample({car(-7, 0, 0.0)}, g, 4));
  return v;
}
std::string tmp_dir(const std::string& name) {
  // Per process (ctest runs tests in parallel); empty: the trainer makes it.
  const std::string d = test_support::fresh_dir("core_model_train", name);
  std::filesystem::remove_all(d);
  return d;
}
// Serves `inner` but fails at the sample() call number `fail_at` (0-based): a run that
// dies in the middle of an epoch, as a killed process does.
class FailingSource : public SampleSource {
 public:
  FailingSource(const SampleSource& inner, int fail_at) : inner_(inner), fail_at_(fail_at) {}
  std::size_t size() const override { return inner_.size(); }
  TrainingSample sample(std::size_t i) const override {
    if (calls_++ == fail_at_) throw Error("FailingSource", "killed");
    return inner_.sample(i);
  }

 private:
  const SampleSource& inner_;
  int fail_at_;
  mutable int calls_ = 0;
};
int csv_rows(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  int n = 0;
  while (std::getline(f, line)) ++n;
  return n - 1;
}
}  // namespace

TEST(Train, CoreOverfitsAHandfulOfFramesByAnOrderOfMagnitude) {
  CoreConfig c = synth::small_config(Method::kCore);
  c.train.epochs = 60;
  c.train.patience = 60;
  // The network's capacity, not the protocol: constant lr, no decay, lambda 1, the very
  // frames again (the schedule and augmentation have tests of their own).
  c.train.warmup_steps = 0;
  c.train.min_lr_ratio = 1.0;
  c.train.weight_decay = 0.0;
  c.train.recon_weight = 1.0;
  c.train.augment = false;
  // The synthetic cars' own size as the one anchor: with the default car + truck sizes
  // (4 anchors a cell) cls fell only 4x in 60 epochs (1.0 to 0.25, 0.10 needed), and
  // one of the two cars was found; the capacity in question is the network's.
  c.detection.anchor_sizes = {{3.9, 1.6, 1.56, -1.12}};
  c.train.out_dir = tmp_dir("overfit");
  CoreModel model(c);
  const VectorSampleSource set(frames(c.bev.grid));
  const TrainResult r = train(model, set, set, c.train);
  ASSERT_EQ(r.history.size(), 60u);
  const double first = r.history.front().train_loss, last = r.history.back().train_loss;
  EXPECT_LT(last, 0.1 * first) << "first " << first << " last " << last;
  EXPECT_LT(r.history.back().train_seg, 0.25 * r.history.front().train_seg);
  EXPECT_LT(r.history.back().train_cls, 0.1 * r.history.front().train_cls);
  EXPECT_EQ(csv_rows(c.train.out_dir + "/loss.csv"), 60);
  EXPECT_EQ(read_png(c.train.out_dir + "/loss.png").width, 640);
  EXPECT_TRUE(std::filesystem::exists(c.train.out_dir + "/best.pt"));
  // The trained model finds the cars of a training frame.
  const TrainingSample s = set.sample(0);
  const Perception p = model.fuse(model.encode(s.ego_cloud, s.ego_pose), {});
  int matched = 0;
  for (const BevBox& gt : s.gt_boxes)
    for (const BevBox& b : p.boxes)
      if (bev_iou(gt, b) >= 0.5) {
        ++matched;
        break;
      }
  EXPECT_EQ(matched, 2) << p.boxes.size() << " boxes";
}

TEST(Train, DeterministicForASeedAndResumable) {
  CoreConfig c = synth::small_config(Method::kCoreNoRecon);
  c.train.epochs = 3;
  c.train.warmup_steps = 2;
  c.train.out_dir = tmp_dir("straight");
  const VectorSampleSource set(frames(c.bev.grid));
  CoreModel a(c);
  const TrainResult straight = train(a, set, set, c.train);
  CoreModel b(c);
  c.train.out_dir = tmp_dir("twice");
  const TrainResult again = train(b, set, set, c.train);
  ASSERT_EQ(again.history.size(), 3u);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(again.history[i].train_loss, straight.history[i].train_loss);

  // Killed in the middle of epoch 3, then resumed from the epoch-2 checkpoint: the same
  // losses, lr and step count as the straight run (the cosine runs over all 3 epochs).
  c.train.out_dir = tmp_dir("resumed");
  CoreModel d(c);
  const FailingSource dying(set, 2 * 4 + 1);
  EXPECT_THROW(train(d, dying, set, c.train), Error);
  CoreModel e(c);
  c.train.resume_from = c.train.out_dir + "/last.pt";
  const TrainResult resumed = train(e, set, set, c.train);
  ASSERT_EQ(resumed.history.size(), 3u);
  EXPECT_EQ(resumed.history[1].train_loss, straight.history[1].train_loss);
  EXPECT_NEAR(resumed.history[2].train_loss, straight.history[2].train_loss,
              1e-4 * straight.history[2].train_loss);
  EXPECT_EQ(resumed.history[2].lr, straight.history[2].lr);
  EXPECT_EQ(resumed.history[2].steps, 12);
  EXPECT_LT(straight.history[2].lr, straight.history[0].lr);  // it decays
}

TEST(Train, ScheduleWarmsUpLinearlyThenDecaysByCosineToTheFloor) {
  TrainConfig c;
  c.warmup_steps = 10;
  c.min_lr_ratio = 0.05;
  EXPECT_DOUBLE_EQ(schedule_factor(c, 0, 110), 0.1);
  EXPECT_DOUBLE_EQ(schedule_factor(c, 4, 110), 0.5);
  EXPECT_DOUBLE_EQ(schedule_factor(c, 10, 110), 1.0);
  EXPECT_NEAR(schedule_factor(c, 59, 110), 0.525, 0.01);  // half-way: the mean of 1 and 0.05
  EXPECT_DOUBLE_EQ(schedule_factor(c, 109, 110), 0.05);
  for (int k = 11; k < 110; ++k)
    EXPECT_LT(schedule_factor(c, k, 110), schedule_factor(c, k - 1, 110));
  c.warmup_steps = 0;
  EXPECT_DOUBLE_EQ(schedule_factor(c, 0, 5), 1.0);
}

TEST(Train, WarmStartedParametersLearnAtTheWarmScaleWithoutDecayOnBnAndBias) {
  CoreConfig c = synth::small_config(Method::kCore);
  c.train.warmup_steps = 0;
  c.train.warm_lr_scale = 0.1;
  const std::string none_pt = tmp_dir("warm") + ".none.pt";
  CoreModel(synth::small_config(Method::kNone)).save(none_pt);
  CoreModel model(c);
  std::vector<std::string> warm;
  EXPECT_GT(init_from_checkpoint(model.impl(), none_pt, &warm), warm.size());  // + BN buffers
  ASSERT_FALSE(warm.empty());
  for (const std::string& name : warm)  // the shared modules, none of core's own
    EXPECT_TRUE(name.rfind("encoder.", 0) == 0 || name.rfind("det.", 0) == 0 ||
                name.rfind("seg.", 0) == 0)
        << name;
  TrainOptimizer optim(model.impl().net, {warm.begin(), warm.end()}, c.train);
  EXPECT_EQ(optim.warm_count(), warm.size());
  EXPECT_DOUBLE_EQ(optim.set_step(0, 100), c.train.learning_rate);
  const auto& groups = optim.adamw().param_groups();
  ASSERT_EQ(groups.size(), 4u);  // warm / new x decayed / not
  std::size_t in_warm = 0;
  for (size_t g = 0; g < 4; ++g) {
    const auto& o = static_cast<const torch::optim::AdamWOptions&>(groups[g].options());
    EXPECT_DOUBLE_EQ(o.lr(), c.train.learning_rate * (g < 2 ? 0.1 : 1.0));
    EXPECT_DOUBLE_EQ(o.weight_decay(), g % 2 == 0 ? c.train.weight_decay : 0.0);
    for (const torch::Tensor& p : groups[g].params()) EXPECT_EQ(p.dim() > 1, g % 2 == 0);
    if (g < 2) in_warm += groups[g].params().size();
  }
  EXPECT_EQ(in_warm, warm.size());
}

TEST(Train, LossSharesOfCoreSumToOneAndCountTheWeightedRecon) {
  CoreConfig c = synth::small_config(Method::kCore);
  c.train.epochs = 1;
  c.train.recon_weight = 3.0;
  c.train.out_dir = tmp_dir("shares");
  CoreModel model(c);
  const VectorSampleSource set(frames(c.bev.grid));
  const EpochRecord e = train(model, set, set, c.train).history.at(0);
  EXPECT_NEAR(e.share_cls + e.share_reg + e.share_seg + e.share_recon, 1.0, 1e-9);
  EXPECT_EQ(e.share_distill, 0.0);
  EXPECT_NEAR(e.share_recon, 3.0 * e.train_recon / e.train_loss, 1e-5);
  EXPECT_NEAR(e.share_cls, e.train_cls / e.train_loss, 1e-5);
  EXPECT_GT(e.lr, 0.0);
  EXPECT_EQ(e.steps, 4);
}
