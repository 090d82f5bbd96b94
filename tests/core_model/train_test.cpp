#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coopsim/common/image.hpp"
#include "coopsim/core_model/trainer.hpp"
#include "synthetic.hpp"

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
  const std::string d = std::string(COOPSIM_BINARY_DIR) + "/test_tmp_core_model/" + name;
  std::filesystem::remove_all(d);
  return d;
}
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
  c.train.out_dir = tmp_dir("overfit");
  CoreModel model(c);
  const VectorSampleSource set(frames(c.bev.grid));
  const TrainResult r = train(model, set, set, c.train);
  ASSERT_EQ(r.history.size(), 60u);
  const double first = r.history.front().train_loss, last = r.history.back().train_loss;
  EXPECT_LT(last, 0.1 * first) << "first " << first << " last " << last;
  EXPECT_LT(r.history.back().train_seg, 0.1 * r.history.front().train_seg);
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

  // Two epochs, then resume for the third: the same losses as the straight run.
  c.train.out_dir = tmp_dir("resumed");
  c.train.epochs = 2;
  CoreModel d(c);
  train(d, set, set, c.train);
  CoreModel e(c);
  c.train.epochs = 3;
  c.train.resume_from = c.train.out_dir + "/last.pt";
  const TrainResult resumed = train(e, set, set, c.train);
  ASSERT_EQ(resumed.history.size(), 3u);
  EXPECT_NEAR(resumed.history[2].train_loss, straight.history[2].train_loss,
              1e-4 * straight.history[2].train_loss);
}
