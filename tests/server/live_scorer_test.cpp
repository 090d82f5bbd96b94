// Bucketing: the synthetic stream (synthetic_run.hpp) has hand-computed per-bucket
// results; the live scorer must give exactly those numbers.
#include <gtest/gtest.h>

#include <map>

#include "coopsim/common/error.hpp"
#include "coopsim/server/live_scorer.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

std::map<BucketKey, BucketMetrics> by_key(const std::vector<BucketMetrics>& rows) {
  std::map<BucketKey, BucketMetrics> out;
  for (const auto& r : rows) out[r.key] = r;
  return out;
}

TEST(Buckets, LabelsOfConditions) {
  ConnectivityCondition c;
  auto keys = buckets_of(c);
  ASSERT_EQ(keys.size(), 6u);
  EXPECT_EQ(keys[0].label, "all");
  EXPECT_EQ(keys[1].label, "0");
  EXPECT_EQ(keys[2].label, "[0,0.1)");
  EXPECT_EQ(keys[3].label, "0");
  EXPECT_EQ(keys[4].label, "none");  // no partner: no distance
  EXPECT_EQ(keys[5].label, "none");
  c.partners_heard = 9, c.loss_rate_observed = 0.5, c.latency_steps = 7;
  c.mean_partner_distance_m = 70.0, c.outage = OutageWindow::kDuring;
  keys = buckets_of(c);
  EXPECT_EQ(keys[1].label, "7+");
  EXPECT_EQ(keys[2].label, "[0.5,1]");
  EXPECT_EQ(keys[3].label, "5+");
  EXPECT_EQ(keys[4].label, "70+");
  EXPECT_EQ(keys[5].label, "during");
  c.mean_partner_distance_m = 19.99;
  EXPECT_EQ(buckets_of(c)[4].label, "[0,20)");
}

TEST(LiveScorer, SyntheticStreamGivesHandComputedBuckets) {
  LiveScorer scorer;
  for (int k = 0; k < 10; ++k) scorer.ingest(test::synthetic_step(k));
  const auto b = by_key(scorer.buckets());
  auto ap = [&](const char* dim, const char* label) {
    const auto it = b.find(BucketKey{dim, label});
    EXPECT_NE(it, b.end()) << dim << " " << label;
    return it == b.end() ? -1.0 : it->second.ap50;
  };
  // all: 15 TP of 20 GT, every TP ranked above every FP -> AP = recall = 0.75.
  EXPECT_DOUBLE_EQ(ap("all", "all"), 0.75);
  EXPECT_DOUBLE_EQ(ap("partners", "0"), 0.5);
  EXPECT_DOUBLE_EQ(ap("partners", "2"), 1.0);
  EXPECT_DOUBLE_EQ(ap("loss", "[0,0.1)"), 0.5);
  EXPECT_DOUBLE_EQ(ap("loss", "[0.1,0.3)"), 1.0);
  EXPECT_DOUBLE_EQ(ap("latency", "1"), 1.0);
  EXPECT_DOUBLE_EQ(ap("distance", "none"), 0.5);
  EXPECT_DOUBLE_EQ(ap("distance", "[20,40)"), 1.0);
  // before = steps 0-3: 6 of 8; during = 4-6: 4 of 6; after = 7-9: 5 of 6.
  EXPECT_DOUBLE_EQ(ap("outage", "before"), 0.75);
  EXPECT_NEAR(ap("outage", "during"), 4.0 / 6.0, 1e-12);
  EXPECT_NEAR(ap("outage", "after"), 5.0 / 6.0, 1e-12);
  const BucketMetrics& all = b.at(BucketKey{"all", "all"});
  EXPECT_DOUBLE_EQ(all.ap70, 0.75);  // exact boxes: IoU 1 passes 0.7 too
  EXPECT_EQ(all.num_gt, 20u);
  EXPECT_EQ(all.cav_steps, 10u);
  EXPECT_DOUBLE_EQ(all.iou_vehicle, 750.0 / 1000.0);
  EXPECT_DOUBLE_EQ(all.iou_road, 1.0);
  EXPECT_DOUBLE_EQ(all.iou_lane, 250.0 / 400.0);
  EXPECT_DOUBLE_EQ(all.bytes_per_message, 2000.0);
  EXPECT_DOUBLE_EQ(all.partners_mean, 1.0);
  EXPECT_EQ(all.drops, 15u);
  const BucketMetrics& p0 = b.at(BucketKey{"partners", "0"});
  EXPECT_EQ(p0.messages, 0u);
  EXPECT_DOUBLE_EQ(p0.iou_vehicle, 0.5);
  EXPECT_EQ(b.size(), 1u + 2 + 2 + 2 + 2 + 3);
}

TEST(LiveScorer, TotalsAndStepRows) {
  LiveScorer scorer;
  StepMetrics last;
  for (int k = 0; k < 10; ++k) {
    last = scorer.ingest(test::synthetic_step(k));
    if (k == 0) {
      EXPECT_DOUBLE_EQ(last.ap50, 0.5);  // step 0 alone: 1 of 2
      EXPECT_EQ(last.messages, 0u);
      EXPECT_DOUBLE_EQ(last.kb_per_message, 0.0);
    }
    if (k == 1) {
      EXPECT_DOUBLE_EQ(last.ap50, 0.75);  // 3 of 4
      EXPECT_DOUBLE_EQ(last.kb_per_message, 2.0);
      EXPECT_DOUBLE_EQ(last.partners_mean, 2.0);
    }
  }
  EXPECT_DOUBLE_EQ(last.rtf, 2.0);
  EXPECT_EQ(last.hard_brakes, 0);
  const RunTotals t = scorer.totals();
  EXPECT_EQ(t.steps, 10u);
  EXPECT_EQ(t.messages, 10u);
  EXPECT_EQ(t.bytes_out, 20000u);
  EXPECT_DOUBLE_EQ(t.bytes_per_message_mean, 2000.0);
  EXPECT_DOUBLE_EQ(t.bytes_per_link.at("cav_0->cav_1"), 5000.0);
  EXPECT_DOUBLE_EQ(t.bytes_per_link.at("cav_0->cav_2"), 15000.0);
  EXPECT_EQ(t.drops.at("lost"), 10u);
  EXPECT_EQ(t.drops.at("late"), 5u);
  EXPECT_DOUBLE_EQ(t.timing_mean_ms.at("inference"), 14.5);
  EXPECT_DOUBLE_EQ(t.partners_mean, 1.0);
  EXPECT_DOUBLE_EQ(t.rtf_mean, 2.0);
  EXPECT_EQ(t.collisions, 1);
  EXPECT_EQ(t.hard_brakes, 2);
  EXPECT_DOUBLE_EQ(t.min_ttc_s, 1.2);
  const std::string png = scorer.latest_frame_png();
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(LiveScorer, RejectsStepsThatDoNotIncrease) {
  LiveScorer scorer;
  scorer.ingest(test::synthetic_step(4));
  EXPECT_THROW(scorer.ingest(test::synthetic_step(4)), Error);
  EXPECT_THROW(scorer.ingest(test::synthetic_step(2)), Error);
  EXPECT_EQ(scorer.last_step(), 4);
}

TEST(LiveScorer, ApEveryNStepsCarriesRowsAndRefreshIsExact) {
  EXPECT_THROW(LiveScorer(0), Error);
  LiveScorer every3(3), exact;
  std::vector<double> carried;
  for (int k = 0; k < 5; ++k) {
    carried.push_back(every3.ingest(test::synthetic_step(k)).ap50);
    exact.ingest(test::synthetic_step(k));
    EXPECT_EQ(every3.touched_buckets().empty(), k != 2) << k;  // refreshed at the 3rd step
  }
  // Steps 0, 1: no refresh yet (0); step 2 refreshes: 0..2 -> 4 of 6; 3, 4 carry it.
  EXPECT_EQ(carried, (std::vector<double>{0.0, 0.0, 4.0 / 6.0, 4.0 / 6.0, 4.0 / 6.0}));
  every3.refresh();
  const auto a = every3.buckets(), b = exact.buckets();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_DOUBLE_EQ(a[i].ap50, b[i].ap50);
  // Replay accumulates without scoring; one refresh gives the exact rows.
  LiveScorer replayed;
  for (int k = 0; k < 5; ++k) replayed.replay(test::synthetic_step(k));
  EXPECT_TRUE(replayed.touched_buckets().empty());
  replayed.refresh();
  EXPECT_EQ(replayed.touched_buckets().size(), b.size());
  EXPECT_DOUBLE_EQ(replayed.buckets().front().ap50, b.front().ap50);
}

TEST(StepRecordJson, RoundTripsAndNamesBadKeys) {
  const StepRecord r = test::synthetic_step(7);
  const StepRecord back = step_record_from_json(step_record_to_json(r), "test");
  EXPECT_EQ(step_record_to_json(back), step_record_to_json(r));
  EXPECT_DOUBLE_EQ(back.safety.min_ttc_s, 1.2);
  EXPECT_EQ(back.cavs.at(0).sent.at(1).bytes, 3000u);
  EXPECT_EQ(back.cavs.at(0).condition.outage, OutageWindow::kAfter);
  try {
    step_record_from_json(R"({"step": 1, "cavs": [{"cav_id": "a", "condition": {"outage": "x"}}]})",
                          "POST");
    FAIL() << "unknown outage accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("outage"), std::string::npos) << e.what();
  }
  EXPECT_THROW(step_record_from_json(R"({"cavs": []})", "POST"), Error);  // no step
  EXPECT_THROW(step_record_from_json("{not json", "POST"), Error);
  EXPECT_THROW(
      step_record_from_json(
          R"({"step": 1, "cavs": [{"cav_id": "a", "condition": {"loss_rate_observed": 1.5}}]})",
          "POST"),
      Error);
  EXPECT_THROW(
      step_record_from_json(R"({"step": 1, "cavs": [{"cav_id": "a", "boxes": [[1, 2]]}]})", "POST"),
      Error);
}

}  // namespace
}  // namespace coopsim::server
