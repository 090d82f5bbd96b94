// The live server's incremental AP equals a from-scratch DetectionAccumulator exactly
// (same doubles, not a tolerance) on a synthetic stream built to stress the ordering:
// scores on a coarse grid (many ties between TPs and FPs across frames), invisible GT
// (ignored predictions), boxes outside the evaluation area, frames without GT, and
// refreshes at irregular intervals (so merges happen at every possible split).
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "coopsim/common/error.hpp"
#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/bucket.hpp"
#include "coopsim/server/live_ap.hpp"
#include "coopsim/server/live_scorer.hpp"

namespace coopsim::server {
namespace {

struct Frame {
  std::vector<BevBox> preds;
  std::vector<GtBox> gt;
};

Frame random_frame(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-60.0, 60.0), jit(-0.6, 0.6), yaw(-3.1, 3.1);
  std::uniform_int_distribution<int> n_gt(0, 6), n_fp(0, 3), score_tick(1, 5), coin(0, 9);
  Frame f;
  const int gts = n_gt(rng);
  for (int i = 0; i < gts; ++i) {
    const BevBox b{pos(rng), pos(rng), 0.8, 4.5, 1.8, 1.6, yaw(rng), 1.0};
    f.gt.push_back({b, coin(rng) != 0});  // one in ten invisible
    if (coin(rng) < 7) {                  // found, with a position error: TP at 0.5 or 0.7 or FP
      BevBox p = b;
      p.x_m += jit(rng), p.y_m += jit(rng) * 0.5;
      p.score = 0.2 * score_tick(rng);  // ties across frames and outcomes
      f.preds.push_back(p);
      if (coin(rng) == 0) f.preds.push_back(p);  // duplicate: an FP with the same score
    }
  }
  const int fps = n_fp(rng);
  for (int i = 0; i < fps; ++i)
    f.preds.push_back({pos(rng), pos(rng), 0.8, 4.5, 1.8, 1.6, yaw(rng), 0.2 * score_tick(rng)});
  return f;
}

void expect_same(const ApResult& live, const ApResult& ref, const std::string& where) {
  EXPECT_EQ(live.defined, ref.defined) << where;
  EXPECT_EQ(live.value, ref.value) << where;  // exact
  EXPECT_EQ(live.num_gt, ref.num_gt) << where;
  EXPECT_EQ(live.num_tp, ref.num_tp) << where;
  EXPECT_EQ(live.num_fp, ref.num_fp) << where;
  EXPECT_EQ(live.num_ignored, ref.num_ignored) << where;
}

TEST(LiveAp, IncrementalEqualsFromScratchAtEveryRefresh) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> gap(1, 7);
  IncrementalAp live;
  DetectionAccumulator ref(EvalArea{}, {0.5, 0.7});
  int next_refresh = gap(rng), checked = 0;
  double last_ap70 = -1;
  for (int k = 0; k < 400; ++k) {
    const Frame f = random_frame(rng);
    ref.add_frame(f.preds, f.gt);
    live.add(match_in_area(f.preds, f.gt, EvalArea{}, {0.5, 0.7}));
    if (k == 0 || k + 1 == next_refresh || k == 399) {
      next_refresh = k + 1 + gap(rng);
      for (const double t : {0.5, 0.7})
        expect_same(live.ap(t), ref.ap(t), "frame " + std::to_string(k) + " @" + std::to_string(t));
      last_ap70 = ref.ap(0.7).value;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  // The stream is not degenerate: some TPs, some FPs, some ignored, AP strictly inside.
  const ApResult r = ref.ap(0.7);
  EXPECT_GT(r.num_tp, 50u);
  EXPECT_GT(r.num_fp, 50u);
  EXPECT_GT(r.num_ignored, 0u);
  EXPECT_GT(last_ap70, 0.05);
  EXPECT_LT(last_ap70, 0.95);
}

TEST(LiveAp, UndefinedWithoutVisibleGtLikeTheAccumulator) {
  IncrementalAp live;
  DetectionAccumulator ref(EvalArea{}, {0.5, 0.7});
  const std::vector<BevBox> preds = {{5, 5, 0.8, 4.5, 1.8, 1.6, 0, 0.7}};
  const std::vector<GtBox> gt = {{BevBox{5, 5, 0.8, 4.5, 1.8, 1.6, 0, 1}, false}};
  ref.add_frame(preds, gt);
  live.add(match_in_area(preds, gt, EvalArea{}, {0.5, 0.7}));
  expect_same(live.ap(0.7), ref.ap(0.7), "invisible only");
  EXPECT_FALSE(live.ap(0.7).defined);
  EXPECT_THROW(live.ap(0.3), coopsim::Error);
}

// Every bucket row of a LiveScorer refreshed every step equals a DetectionAccumulator
// fed, from scratch, exactly the CAV-steps that landed in that bucket.
TEST(LiveAp, LiveScorerBucketsEqualFromScratchPerBucket) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> partners(0, 3), latency(0, 2);
  LiveScorer scorer(1);
  std::map<BucketKey, DetectionAccumulator> ref;
  for (int step = 0; step < 60; ++step) {
    StepRecord r;
    r.step = step;
    for (int c = 0; c < 4; ++c) {
      CavStep cav;
      cav.cav_id = "cav_" + std::to_string(c);
      const Frame f = random_frame(rng);
      cav.boxes = f.preds, cav.gt = f.gt;
      cav.condition.partners_heard = partners(rng);
      cav.condition.latency_steps = latency(rng);
      cav.condition.mean_partner_distance_m = cav.condition.partners_heard ? 25.0 : 0.0;
      for (const BucketKey& key : buckets_of(cav.condition))
        ref.try_emplace(key, EvalArea{}, std::vector<double>{0.5, 0.7})
            .first->second.add_frame(cav.boxes, cav.gt);
      r.cavs.push_back(cav);
    }
    const StepMetrics m = scorer.ingest(r);
    EXPECT_EQ(m.ap70, ref.at(BucketKey{"all", "all"}).ap(0.7).value) << "step " << step;
    EXPECT_EQ(m.ap50, ref.at(BucketKey{"all", "all"}).ap(0.5).value) << "step " << step;
  }
  const std::vector<BucketMetrics> rows = scorer.buckets();
  ASSERT_EQ(rows.size(), ref.size());
  for (const BucketMetrics& row : rows) {
    const DetectionAccumulator& d = ref.at(row.key);
    const std::string where = row.key.dimension + "/" + row.key.label;
    EXPECT_EQ(row.ap50, d.ap(0.5).value) << where;
    EXPECT_EQ(row.ap70, d.ap(0.7).value) << where;
    EXPECT_EQ(row.ap70_defined, d.ap(0.7).defined) << where;
    EXPECT_EQ(row.num_gt, d.ap(0.5).num_gt) << where;
  }
}

}  // namespace
}  // namespace coopsim::server
