// AP on tiny detection lists whose answers are computed by hand in the comments.
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/common/error.hpp"
#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/bootstrap.hpp"

using namespace coopsim;
using namespace coopsim::server;

namespace {

BevBox box(double x, double y, double score = 1.0, double l = 4.0, double w = 2.0, double yaw = 0) {
  BevBox b;
  b.x_m = x;
  b.y_m = y;
  b.length_m = l;
  b.width_m = w;
  b.yaw_rad = yaw;
  b.score = score;
  return b;
}

GtBox gt(double x, double y, bool visible = true) {
  return {box(x, y), visible};
}

// GT boxes spread 10 m apart along x.
std::vector<GtBox> row_of_gt(int n) {
  std::vector<GtBox> g;
  for (int i = 0; i < n; ++i) g.push_back(gt(10.0 * i, 0));
  return g;
}

}  // namespace

TEST(Ap, VocInterpolationOfAKnownCurve) {
  // Precision 1 up to recall 0.5, then 0.5 up to 1: 0.5 * 1 + 0.5 * 0.5.
  EXPECT_DOUBLE_EQ(voc_ap({0.5, 0.5, 1.0}, {1.0, 0.5, 0.5}), 0.75);
  EXPECT_DOUBLE_EQ(voc_ap({}, {}), 0.0);
}

TEST(Ap, PerfectDetectionsGiveOne) {
  DetectionAccumulator acc;
  const auto g = row_of_gt(3);
  acc.add_frame({box(0, 0, 0.9), box(10, 0, 0.8), box(20, 0, 0.7)}, g);
  acc.add_frame({box(0, 0, 0.6), box(10, 0, 0.5), box(20, 0, 0.4)}, g);
  for (const double t : {0.3, 0.5, 0.7}) {
    const ApResult r = acc.ap(t);
    EXPECT_TRUE(r.defined);
    EXPECT_DOUBLE_EQ(r.value, 1.0);
    EXPECT_EQ(r.num_gt, 6u);
    EXPECT_EQ(r.num_tp, 6u);
    EXPECT_EQ(r.num_fp, 0u);
  }
}

TEST(Ap, AllWrongGiveZero) {
  DetectionAccumulator acc;
  acc.add_frame({box(5, 5, 0.9), box(15, 5, 0.8)}, row_of_gt(2));
  const ApResult r = acc.ap(0.3);
  EXPECT_DOUBLE_EQ(r.value, 0.0);
  EXPECT_EQ(r.num_fp, 2u);
  EXPECT_EQ(r.num_tp, 0u);
}

TEST(Ap, DuplicateIsAFalsePositive) {
  // GT at 0 and 10. TP (0.9), duplicate on the same GT (0.8), TP (0.7):
  // recall .5 .5 1, precision 1 .5 .667 -> AP = .5 * 1 + .5 * 2/3 = 5/6.
  DetectionAccumulator acc;
  acc.add_frame({box(0, 0, 0.9), box(0.05, 0, 0.8), box(10, 0, 0.7)}, row_of_gt(2));
  const ApResult r = acc.ap(0.7);
  EXPECT_NEAR(r.value, 5.0 / 6.0, 1e-12);
  EXPECT_EQ(r.num_tp, 2u);
  EXPECT_EQ(r.num_fp, 1u);
}

TEST(Ap, MissedObjectsCapRecall) {
  // 4 GT, 2 found with precision 1: AP = recall = 0.5.
  DetectionAccumulator acc;
  acc.add_frame({box(0, 0, 0.9), box(10, 0, 0.8)}, row_of_gt(4));
  EXPECT_DOUBLE_EQ(acc.ap(0.5).value, 0.5);
}

TEST(Ap, HandComputedMixedCaseWithInterpolation) {
  // 5 GT; by score: TP FP TP FP FP TP (one GT never found).
  //   recall    .2  .2  .4  .4  .4  .6
  //   precision 1   .5  2/3 .5  .4  .5
  //   interpolated (max to the right): 1, 2/3, 2/3, .5, .5, .5
  //   AP = .2 * 1 + .2 * 2/3 + .2 * .5 = 13/30.
  DetectionAccumulator acc;
  acc.add_frame({box(0, 0, 0.95), box(5, 30, 0.9), box(10, 0, 0.85), box(15, 30, 0.8),
                 box(25, 30, 0.75), box(20, 0, 0.7)},
                row_of_gt(5));
  const ApResult r = acc.ap(0.5);
  EXPECT_NEAR(r.value, 13.0 / 30.0, 1e-12);
  ASSERT_EQ(r.curve.size(), 6u);
  EXPECT_DOUBLE_EQ(r.curve[2].recall, 0.4);
  EXPECT_NEAR(r.curve[2].precision, 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.curve[5].recall, 0.6);
  EXPECT_DOUBLE_EQ(r.curve[5].precision, 0.5);
  EXPECT_DOUBLE_EQ(r.curve[5].score, 0.7);
}

TEST(Ap, GlobalAndPerFrameSortingDiffer) {
  // Frame A: 1 GT, TP at 0.9                  -> frame AP 1.
  // Frame B: 1 GT, FP at 0.95 then TP at 0.3  -> recall 0, 1; precision 0, .5 -> AP .5.
  // Per frame: (1 + .5) / 2 = .75.
  // Global, by score: FP(.95) TP(.9) TP(.3), 2 GT: recall 0 .5 1, precision 0 .5 2/3;
  //   interpolated 2/3 everywhere -> AP = 2/3.
  DetectionAccumulator acc;
  acc.add_frame({box(0, 0, 0.9)}, {gt(0, 0)});
  acc.add_frame({box(20, 20, 0.95), box(0, 0, 0.3)}, {gt(0, 0)});
  EXPECT_NEAR(acc.ap(0.5, ApSorting::kGlobal).value, 2.0 / 3.0, 1e-12);
  const ApResult per_frame = acc.ap(0.5, ApSorting::kPerFrame);
  EXPECT_NEAR(per_frame.value, 0.75, 1e-12);
  EXPECT_EQ(per_frame.frames_scored, 2u);
}

TEST(Ap, PerFrameSkipsFramesWithoutGroundTruth) {
  // The empty frame's FP is outside every frame's average.
  DetectionAccumulator acc;
  acc.add_frame({box(0, 0, 0.9)}, {gt(0, 0)});
  acc.add_frame({box(5, 5, 0.99)}, {});
  EXPECT_DOUBLE_EQ(acc.ap(0.5, ApSorting::kPerFrame).value, 1.0);
  EXPECT_EQ(acc.ap(0.5, ApSorting::kPerFrame).frames_scored, 1u);
  // Globally that FP ranks first: recall 0 then 1 at precision .5 -> AP .5.
  EXPECT_DOUBLE_EQ(acc.ap(0.5).value, 0.5);
}

TEST(Ap, InvisibleGroundTruthIsNeitherMissedNorFalsePositive) {
  // Visible GT at 0, invisible at 20. A detection on the invisible one is ignored; the
  // invisible box is not a miss. Without the rule: FP first, TP second -> AP .5.
  DetectionAccumulator acc;
  acc.add_frame({box(20, 0, 0.9), box(0, 0, 0.8)}, {gt(0, 0), gt(20, 0, false)});
  acc.add_frame({box(0, 0, 0.7)}, {gt(0, 0), gt(40, 0, false)});
  const ApResult r = acc.ap(0.5);
  EXPECT_DOUBLE_EQ(r.value, 1.0);
  EXPECT_EQ(r.num_gt, 2u);
  EXPECT_EQ(r.num_ignored, 1u);
  EXPECT_EQ(r.num_fp, 0u);
  // A visible box takes precedence: a prediction covering both is a TP.
  const auto outcome = match_frame({box(0, 0)}, {gt(0, 0, false), gt(0, 0)}, 0.5);
  EXPECT_EQ(outcome[0], MatchOutcome::kTruePositive);
}

TEST(Ap, RangeFilterDropsBoxesFromBothSides) {
  // GT at 60 m is outside the 51.2 m square: its miss does not count, and the
  // prediction at (-60, 0) with no GT is not an FP.
  DetectionAccumulator square;  // default: |x|, |y| <= 51.2
  square.add_frame({box(0, 0, 0.9), box(-60, 0, 0.95)}, {gt(0, 0), gt(60, 0)});
  EXPECT_DOUBLE_EQ(square.ap(0.5).value, 1.0);
  EXPECT_EQ(square.ap(0.5).num_gt, 1u);
  EXPECT_EQ(square.ap(0.5).num_fp, 0u);
  DetectionAccumulator everything(EvalArea::square(1000));
  everything.add_frame({box(0, 0, 0.9), box(-60, 0, 0.95)}, {gt(0, 0), gt(60, 0)});
  // FP(.95) TP(.9) with 2 GT: recall 0, .5; precision 0, .5 -> .25.
  EXPECT_DOUBLE_EQ(everything.ap(0.5).value, 0.25);
  // A disc of 20 m drops (15, 15) (21.2 m away) but keeps (0, 19).
  DetectionAccumulator disc(EvalArea::disc(20));
  disc.add_frame({box(0, 19, 0.9)}, {gt(0, 19), gt(15, 15)});
  EXPECT_DOUBLE_EQ(disc.ap(0.5).value, 1.0);
}

TEST(Ap, ThresholdsSeparateLooseFromTightBoxes) {
  // Shift 0.8 m along a 4 x 2 box: intersection 3.2 x 2 = 6.4, union 9.6 -> IoU 2/3.
  DetectionAccumulator acc;
  acc.add_frame({box(0.8, 0, 0.9)}, {gt(0, 0)});
  EXPECT_DOUBLE_EQ(acc.ap(0.3).value, 1.0);
  EXPECT_DOUBLE_EQ(acc.ap(0.5).value, 1.0);
  EXPECT_DOUBLE_EQ(acc.ap(0.7).value, 0.0);
  // A 2 m square against itself rotated 45 deg: octagon overlap, IoU = 1/sqrt(2) = .7071.
  DetectionAccumulator rot(EvalArea{}, {0.7, 0.71});
  rot.add_frame({box(0, 0, 1, 2, 2, kPi / 4)}, {{box(0, 0, 1, 2, 2), true}});
  EXPECT_DOUBLE_EQ(rot.ap(0.7).value, 1.0);
  EXPECT_DOUBLE_EQ(rot.ap(0.71).value, 0.0);
  EXPECT_NEAR(bev_iou(box(0, 0, 1, 2, 2, kPi / 4), box(0, 0, 1, 2, 2)), 1.0 / std::sqrt(2.0), 1e-9);
}

TEST(Ap, NoGroundTruthIsUndefinedNotNaN) {
  DetectionAccumulator acc;
  acc.add_frame({box(0, 0, 0.9)}, {gt(0, 0, false)});
  acc.add_frame({}, {gt(80, 0)});  // outside the area
  const ApResult r = acc.ap(0.5);
  EXPECT_FALSE(r.defined);
  EXPECT_EQ(r.value, 0.0);
  EXPECT_NE(r.reason.find("no visible ground truth"), std::string::npos);
  EXPECT_FALSE(acc.ap(0.5, ApSorting::kPerFrame).defined);
  EXPECT_THROW(acc.ap(0.6), Error);  // not accumulated
  EXPECT_THROW(DetectionAccumulator(EvalArea{}, {1.5}), Error);
}

// The AP score floor: the 0.25 operating cut drops two true positives at 0.2 and 0.1,
// whose recall the floor's curve keeps. 4 GT; scores 0.9 TP, 0.8 FP, 0.2 TP, 0.1 TP.
// Cut: P/R points (1, 0.25), (0.5, 0.25): AP 0.25. Floor: + (0.667, 0.5), (0.75, 0.75):
// 0.25 * 1 + 0.25 * 0.75 + 0.25 * 0.75 = 0.625. The operating point stays that of the cut.
TEST(Ap, ScoreFloorKeepsLowScorePredictionsInTheCurve) {
  const std::vector<GtBox> g = row_of_gt(4);
  const std::vector<BevBox> floor = {box(0, 0, 0.9), box(5, 5, 0.8), box(10, 0, 0.2),
                                     box(20, 0, 0.1)};
  std::vector<BevBox> cut;
  for (const auto& b : floor)
    if (b.score >= 0.25) cut.push_back(b);
  DetectionAccumulator with_floor({}, {0.5}), with_cut({}, {0.5});
  with_floor.add_frame(floor, g);
  with_cut.add_frame(cut, g);
  EXPECT_DOUBLE_EQ(with_cut.ap(0.5).value, 0.25);
  EXPECT_DOUBLE_EQ(with_floor.ap(0.5).value, 0.625);
  EXPECT_GE(with_floor.ap(0.5).value, with_cut.ap(0.5).value);
  const auto op = with_floor.at_score(0.5, 0.25);
  EXPECT_EQ(op.tp, 1u);
  EXPECT_EQ(op.fp, 1u);
  EXPECT_DOUBLE_EQ(op.precision, 0.5);
  EXPECT_DOUBLE_EQ(op.recall, 0.25);
}

namespace {

// A frame of `n_gt` GT with `tp` hits and `fp` misses at descending scores from `top`.
AreaMatch frame_match(std::size_t n_gt, int tp, int fp, double top) {
  std::vector<BevBox> preds;
  for (int i = 0; i < tp; ++i) preds.push_back(box(10.0 * i, 0, top - 0.01 * i));
  for (int i = 0; i < fp; ++i) preds.push_back(box(10.0 * i, 50, top - 0.005 - 0.01 * i));
  return match_in_area(preds, row_of_gt(static_cast<int>(n_gt)), EvalArea::square(100), {0.5, 0.7});
}

}  // namespace

// Weights 1 give DetectionAccumulator's numbers; the interval holds the point estimate,
// is the same for a seed and moves with another.
TEST(Bootstrap, UnitWeightsAreThePointEstimateAndIntervalsHoldIt) {
  TimeStepBootstrap boot({0.5, 0.7});
  DetectionAccumulator acc(EvalArea::square(100), {0.5, 0.7}),
      alone(EvalArea::square(100), {0.5, 0.7});
  for (int f = 0; f < 20; ++f) {
    const AreaMatch m = frame_match(4, f % 4, (f * 7) % 3, 0.3 + 0.03 * f);
    acc.add_match(m);
    if (f % 2 == 0) alone.add_match(m);
    boot.add_frame({"r", "s", f}, f % 2 == 0 ? "0" : "1+", m, false, {});
  }
  const std::vector<double> ones(boot.time_steps(), 1.0);
  double ap = -1;
  for (const auto sorting : {ApSorting::kGlobal, ApSorting::kPerFrame}) {
    ASSERT_TRUE(boot.weighted_ap(0, ones, "", sorting, ap));
    EXPECT_NEAR(ap, acc.ap(0.5, sorting).value, 1e-12);
    ASSERT_TRUE(boot.weighted_ap(0, ones, "0", sorting, ap));
    EXPECT_NEAR(ap, alone.ap(0.5, sorting).value, 1e-12);
  }
  const BootstrapResult r = boot.run(500, 7, ApSorting::kGlobal);
  EXPECT_EQ(r.time_steps, 20u);
  for (std::size_t t = 0; t < 2; ++t) {
    const double point = acc.ap(t == 0 ? 0.5 : 0.7).value;
    ASSERT_TRUE(r.ap[t].defined);
    EXPECT_LE(r.ap[t].lo, point);
    EXPECT_GE(r.ap[t].hi, point);
    EXPECT_LT(r.ap[t].lo, r.ap[t].hi) << "20 different time steps give a real spread";
  }
  const BootstrapResult again = boot.run(500, 7, ApSorting::kGlobal);
  const BootstrapResult other = boot.run(500, 8, ApSorting::kGlobal);
  EXPECT_EQ(again.ap[0].lo, r.ap[0].lo);
  EXPECT_EQ(again.ap[0].hi, r.ap[0].hi);
  EXPECT_EQ(again.bucket.at("1+")[1].lo, r.bucket.at("1+")[1].lo);
  EXPECT_TRUE(other.ap[0].lo != r.ap[0].lo || other.ap[0].hi != r.ap[0].hi);
  EXPECT_FALSE(r.seg[0].defined) << "no masks were added";
}

// Every time step identical: every replicate is the same pool, so lo == hi == the
// point. And ego-frames of one time step move together: one time step made of a
// perfect and a useless ego-frame still gives a single value.
TEST(Bootstrap, IdenticalTimeStepsAndOneTimeStepAreDegenerate) {
  TimeStepBootstrap same({0.5, 0.7});
  DetectionAccumulator acc(EvalArea::square(100), {0.5, 0.7});
  for (int f = 0; f < 10; ++f) {
    const AreaMatch m = frame_match(3, 2, 1, 0.9);
    acc.add_match(m);
    same.add_frame({"r", "s", f}, "1+", m, true,
                   {SegPixels{5, 10}, SegPixels{0, 0}, SegPixels{1, 4}});
  }
  const BootstrapResult r = same.run(200, 3, ApSorting::kGlobal);
  EXPECT_DOUBLE_EQ(r.ap[0].lo, r.ap[0].hi);
  EXPECT_NEAR(r.ap[0].lo, acc.ap(0.5).value, 1e-12);
  EXPECT_DOUBLE_EQ(r.seg[0].lo, 0.5);
  EXPECT_DOUBLE_EQ(r.seg[0].hi, 0.5);
  EXPECT_FALSE(r.seg[1].defined) << "union 0 in every frame";

  TimeStepBootstrap one({0.5, 0.7});
  one.add_frame({"r", "s", 0}, "1+", frame_match(3, 3, 0, 0.9), false, {});
  one.add_frame({"r", "s", 0}, "1+", frame_match(3, 0, 3, 0.8), false, {});
  EXPECT_EQ(one.time_steps(), 1u);
  EXPECT_EQ(one.frames(), 2u);
  const BootstrapResult o = one.run(100, 1, ApSorting::kGlobal);
  EXPECT_DOUBLE_EQ(o.ap[0].lo, o.ap[0].hi);
}

TEST(Bootstrap, PercentileInterpolates) {
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({3, 1, 2, 4}, 1.0), 4.0);
  EXPECT_THROW(percentile({}, 0.5), Error);
}
