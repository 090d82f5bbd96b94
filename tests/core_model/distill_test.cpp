#include "distill.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/trainer.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "losses.hpp"
#include "synthetic.hpp"

using namespace coopsim;
using namespace coopsim::core_model;
using coopsim::core_model::synth::car;

namespace {
std::string tmp_path(const std::string& name) {
  return coopsim::test_support::fresh_dir("distill", name) + "/" + name;
}
// A saved (untrained, seeded) checkpoint of `method` on the small grid.
std::string saved(Method method) {
  const std::string path = tmp_path(method_name(method) + ".pt");
  CoreModel(synth::small_config(method)).save(path);
  return path;
}
TrainingSample sample() {
  return synth::scene_sample({car(3, 1, 0.0), car(-6, -2, kPi / 2)},
                             synth::small_config(Method::kCore).bev.grid, 1);
}
}  // namespace

TEST(Distill, TermIsZeroWhenTheStudentHasTheTeachersFeatures) {
  const CoreConfig student = synth::small_config(Method::kCore);
  const std::string teacher = saved(Method::kEarly);
  for (const bool occupied_only : {false, true}) {
    const Distiller d(student, teacher, occupied_only);
    const DistillTarget t = d.target(sample());
    ASSERT_EQ(t.features.dim(), 4);
    EXPECT_EQ(t.features.size(1), student.net.feature_channels);
    EXPECT_EQ(distill_loss(t.features.clone(), t).item<double>(), 0.0);
    EXPECT_GT(distill_loss(t.features + 0.5, t).item<double>(), 0.2);  // 0.25 everywhere counted
    if (occupied_only) {
      const double occupied = t.weight.sum().item<double>();
      EXPECT_GT(occupied, 0.0);
      EXPECT_LT(occupied, static_cast<double>(t.weight.numel()));
      EXPECT_NEAR(distill_loss(t.features + 0.5, t).item<double>(), 0.25, 1e-5);
    }
  }
}

TEST(Distill, GradientsReachTheStudentOnlyAndTheTeacherStaysFrozen) {
  const CoreConfig c = synth::small_config(Method::kCore);
  const Distiller d(c, saved(Method::kEarly), false);
  CoreModel student(c);
  CoreModel::Impl& m = student.impl();
  m.net->train();
  const TrainingSample s = sample();
  const DistillTarget before = d.target(s);
  EXPECT_FALSE(before.features.requires_grad());
  torch::optim::SGD sgd(m.net->parameters(), torch::optim::SGDOptions(0.05));
  double first = 0, last = 0;
  for (int i = 0; i < 5; ++i) {
    const LossTerms l = forward_loss(m, prepare_sample(m, s), 1.0);
    const torch::Tensor kd = distill_loss(l.fused, d.target(s));
    sgd.zero_grad();
    kd.backward();
    const torch::Tensor g = m.net->encoder->parameters().front().grad();
    ASSERT_TRUE(g.defined());
    EXPECT_GT(g.abs().sum().item<double>(), 0.0);
    sgd.step();
    (i == 0 ? first : last) = kd.item<double>();
  }
  EXPECT_LT(last, first);  // the student moves towards the teacher ...
  EXPECT_TRUE(torch::equal(d.target(s).features, before.features));  // ... which does not move
}

TEST(Distill, RefusesATeacherThatIsNotEarly) {
  const CoreConfig c = synth::small_config(Method::kCore);
  try {
    const Distiller d(c, saved(Method::kNone), false);
    FAIL() << "a none checkpoint was accepted as the teacher";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("must be an `early` checkpoint"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("'none'"), std::string::npos) << e.what();
  }
  CoreConfig early = synth::small_config(Method::kEarly);
  early.train.distill_from = saved(Method::kEarly);
  EXPECT_THROW(validate(early, "test"), Error);  // early cannot be its own student
}

TEST(Distill, TrainerReportsTheTermAndItsShare) {
  CoreConfig c = synth::small_config(Method::kFCooper);
  c.train.epochs = 1;
  c.train.out_dir = tmp_path("train");
  std::filesystem::remove_all(c.train.out_dir);
  c.train.distill_from = saved(Method::kEarly);
  c.train.distill_weight = 2.0;
  CoreModel model(c);
  const VectorSampleSource set({sample(), sample()});
  const TrainResult r = train(model, set, set, c.train);
  ASSERT_EQ(r.history.size(), 1u);
  const EpochRecord& e = r.history[0];
  EXPECT_GT(e.train_distill, 0.0);
  EXPECT_NEAR(e.share_distill, 2.0 * e.train_distill / e.train_loss, 1e-6);
  EXPECT_NEAR(e.share_cls + e.share_reg + e.share_seg + e.share_recon + e.share_distill, 1.0, 1e-9);
  std::ifstream csv(c.train.out_dir + "/loss.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_NE(header.find("train_distill"), std::string::npos) << header;
  EXPECT_NE(header.find("share_distill"), std::string::npos) << header;
}
