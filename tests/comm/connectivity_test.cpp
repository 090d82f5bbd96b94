// The connectivity model changes who hears whom exactly as configured: hand-computed
// range / partner / latency / budget / outage cases, loss rates within binomial
// tolerance, Gilbert-Elliott burst lengths, and determinism for a seed.
#include <gtest/gtest.h>

#include <cmath>

#include "coopsim/comm/connectivity.hpp"
#include "coopsim/comm/validation.hpp"

using namespace coopsim::comm;

namespace {

Offer offer(const std::string& sender, int64_t step, double x, double y, uint64_t bytes = 100,
            uint64_t id = 0) {
  Offer o;
  o.sender = sender;
  o.capture_step = step;
  o.sender_pose.x_m = x;
  o.sender_pose.y_m = y;
  o.bytes = bytes;
  o.payload_id = id;
  return o;
}

Receiver at(const std::string& id, double x, double y) {
  Receiver r;
  r.id = id;
  r.pose.x_m = x;
  r.pose.y_m = y;
  return r;
}

// Outcome of sender's message for `receiver` among the decisions (fails when absent).
LinkOutcome outcome(const std::vector<LinkDecision>& d, const std::string& sender,
                    const std::string& receiver = "ego") {
  for (const auto& x : d) {
    if (x.sender == sender && x.receiver == receiver) return x.outcome;
  }
  ADD_FAILURE() << "no decision for " << sender << " -> " << receiver;
  return LinkOutcome::expired;
}

}  // namespace

TEST(Connectivity, RangeIsInclusiveAndUsesPlanarDistance) {
  ConnectivityConfig c;  // range 70 m
  ConnectivityModel m(c, 1);
  m.submit(offer("a", 0, 69.9, 0));
  m.submit(offer("b", 0, 70.1, 0));
  m.submit(offer("c", 0, 42, 56));  // exactly 70 m
  m.submit(offer("ego", 0, 0, 0));  // never hears itself
  const auto d = m.deliver(0, {at("ego", 0, 0)});
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(outcome(d, "a"), LinkOutcome::delivered);
  EXPECT_EQ(outcome(d, "b"), LinkOutcome::out_of_range);
  EXPECT_EQ(outcome(d, "c"), LinkOutcome::delivered);
  EXPECT_DOUBLE_EQ(d[0].distance_m, 69.9);  // nearest first
  EXPECT_EQ(d[0].sender, "a");
}

TEST(Connectivity, MaxPartnersKeepsTheNearest) {
  ConnectivityConfig c;
  c.max_partners = 2;
  ConnectivityModel m(c, 1);
  m.submit(offer("far", 0, 40, 0));
  m.submit(offer("near", 0, 0, 10));
  m.submit(offer("mid_b", 0, -20, 0));
  m.submit(offer("mid_a", 0, 20, 0));  // tie with mid_b: the id decides
  m.submit(offer("away", 0, 100, 0));  // out of range does not take a partner slot
  const auto d = m.deliver(0, {at("ego", 0, 0)});
  EXPECT_EQ(outcome(d, "near"), LinkOutcome::delivered);
  EXPECT_EQ(outcome(d, "mid_a"), LinkOutcome::delivered);
  EXPECT_EQ(outcome(d, "mid_b"), LinkOutcome::over_max_partners);
  EXPECT_EQ(outcome(d, "far"), LinkOutcome::over_max_partners);
  EXPECT_EQ(outcome(d, "away"), LinkOutcome::out_of_range);
}

TEST(Connectivity, LatencyDelaysByStepsWithTheCapturePose) {
  ConnectivityConfig c;
  c.latency_steps = 2;
  ConnectivityModel m(c, 1);
  m.submit(offer("a", 5, 60, 0, 100, 55));
  EXPECT_TRUE(m.deliver(5, {at("ego", 0, 0)}).empty());
  EXPECT_TRUE(m.deliver(6, {at("ego", 0, 0)}).empty());
  auto d = m.deliver(7, {at("ego", 0, 0), at("b", -20, 0)});
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].outcome, LinkOutcome::delivered);
  EXPECT_EQ(d[0].capture_step, 5);
  EXPECT_EQ(d[0].deliver_step, 7);
  EXPECT_EQ(d[0].payload_id, 55u);
  // b at step 7 is 80 m from where a was at capture: out of range.
  EXPECT_EQ(outcome(d, "a", "b"), LinkOutcome::out_of_range);
  EXPECT_DOUBLE_EQ(d[1].distance_m, 80.0);
  // Captured at 3, due at 5, but step 5 has already been served: expired.
  m.submit(offer("a", 3, 10, 0));
  d = m.deliver(8, {at("ego", 0, 0)});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].outcome, LinkOutcome::expired);
  EXPECT_THROW(m.deliver(7, {}), coopsim::Error);
}

TEST(Connectivity, BudgetDropsAndReportsTheRatioThatFits) {
  ConnectivityConfig c;
  c.budget_bytes_per_step = 1000;
  ConnectivityModel m(c, 1);
  EXPECT_DOUBLE_EQ(m.budget_ratio(800), 1.0);
  EXPECT_DOUBLE_EQ(m.budget_ratio(1600), 0.625);
  m.submit(offer("big", 0, 10, 0, 1600));
  m.submit(offer("small", 0, 20, 0, 800));
  m.submit(offer("two", 0, 30, 0, 600, 1));
  m.submit(offer("two", 0, 30, 0, 600, 2));  // same link, same step: 1200 > 1000
  const auto d = m.deliver(0, {at("ego", 0, 0)});
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].sender, "big");
  EXPECT_EQ(d[0].outcome, LinkOutcome::over_budget);
  EXPECT_DOUBLE_EQ(d[0].fit_ratio, 0.625);
  EXPECT_EQ(d[1].outcome, LinkOutcome::delivered);
  EXPECT_EQ(d[2].outcome, LinkOutcome::delivered);
  EXPECT_EQ(d[2].payload_id, 1u);
  EXPECT_EQ(d[3].outcome, LinkOutcome::over_budget);
  EXPECT_DOUBLE_EQ(d[3].fit_ratio, 400.0 / 600.0);
  ConnectivityModel unlimited(ConnectivityConfig{}, 1);
  EXPECT_DOUBLE_EQ(unlimited.budget_ratio(1u << 30), 1.0);
}

TEST(Connectivity, ScheduledOutagesOfACavAllCavsAndAnArea) {
  ConnectivityConfig c;
  Outage cav;
  cav.cav = "a";
  cav.begin_step = 10;
  cav.end_step = 20;
  Outage area;
  area.is_area = true;
  area.xmin_m = 100;
  area.ymin_m = -10;
  area.xmax_m = 120;
  area.ymax_m = 10;
  area.begin_step = 0;
  area.end_step = 50;
  Outage all;
  all.cav = "*";
  all.begin_step = 60;
  all.end_step = 61;
  c.outages = {cav, area, all};
  ConnectivityModel m(c, 1);
  for (int64_t s : {9, 10, 19, 20}) {
    m.submit(offer("a", s, 10, 0));
    m.submit(offer("b", s, 110, 0));  // inside the area until step 50
    const auto d = m.deliver(s, {at("ego", 50, 0), at("a", 20, 0)});
    const bool a_off = s >= 10 && s < 20;
    EXPECT_EQ(outcome(d, "a"), a_off ? LinkOutcome::outage : LinkOutcome::delivered) << s;
    EXPECT_EQ(outcome(d, "b"), LinkOutcome::outage) << s;
    // a as a receiver is offline too: it hears nobody.
    EXPECT_EQ(outcome(d, "b", "a"), LinkOutcome::outage) << s;
  }
  m.submit(offer("b", 55, 110, 0));
  EXPECT_EQ(outcome(m.deliver(55, {at("ego", 50, 0)}), "b"), LinkOutcome::delivered);
  m.submit(offer("b", 60, 60, 0));
  EXPECT_EQ(outcome(m.deliver(60, {at("ego", 50, 0)}), "b"), LinkOutcome::outage);
  EXPECT_TRUE(m.offline("zzz", {}, 60));
  EXPECT_FALSE(m.offline("zzz", {}, 61));
}

TEST(Connectivity, BernoulliLossRateWithinBinomialTolerance) {
  ConnectivityConfig c;
  c.loss.model = LossModel::bernoulli;
  c.loss.p = 0.2;
  ConnectivityModel m(c, 7);
  const int n = 20000;
  int lost = 0;
  for (int s = 0; s < n; ++s) {
    m.submit(offer("a", s, 10, 0));
    lost += m.deliver(s, {at("ego", 0, 0)})[0].outcome == LinkOutcome::lost;
  }
  const double sd = std::sqrt(n * 0.2 * 0.8);  // 56.6
  EXPECT_NEAR(lost, n * 0.2, 4 * sd);
}

TEST(Connectivity, GilbertElliottBurstLengthAndLossRateAsConfigured) {
  ConnectivityConfig c;
  c.loss.model = LossModel::gilbert_elliott;
  c.loss.p_good_to_bad = 0.05;
  c.loss.p_bad_to_good = 0.25;  // mean bad burst 1 / 0.25 = 4 steps
  c.loss.loss_good = 0.0;
  c.loss.loss_bad = 1.0;
  ConnectivityModel m(c, 11);
  const int n = 60000;
  int lost = 0, bursts = 0, run = 0;
  for (int s = 0; s < n; ++s) {
    m.submit(offer("a", s, 10, 0));
    const bool is_lost = m.deliver(s, {at("ego", 0, 0)})[0].outcome == LinkOutcome::lost;
    lost += is_lost;
    if (is_lost) {
      ++run;
    } else if (run > 0) {
      ++bursts;
      run = 0;
    }
  }
  ASSERT_GT(bursts, 1000);
  // Geometric bursts: sd 3.46 per burst, ~2500 bursts -> standard error ~0.07.
  EXPECT_NEAR(double(lost) / bursts, 4.0, 0.3);
  EXPECT_NEAR(double(lost) / n, 0.05 / 0.30, 0.02);  // stationary P(bad)
}

TEST(Connectivity, DeterministicForASeedIndependentOfCallOrder) {
  ConnectivityConfig c;
  c.loss.model = LossModel::gilbert_elliott;
  c.loss.p_good_to_bad = 0.2;
  c.loss.p_bad_to_good = 0.3;
  c.loss.loss_good = 0.1;
  c.loss.loss_bad = 0.9;
  auto run = [&](uint64_t seed, bool reversed, int stride) {
    ConnectivityModel m(c, seed);
    std::vector<std::string> out;
    for (int s = 0; s < 400; s += stride) {
      for (const char* who : {"a", "b", "c"}) m.submit(offer(who, s, 5, 5));
      std::vector<Receiver> rs = {at("a", 0, 0), at("b", 1, 0), at("c", 0, 1)};
      if (reversed) std::reverse(rs.begin(), rs.end());
      for (const auto& d : m.deliver(s, rs)) {
        if (s % 2 == 0) {
          out.push_back(d.sender + d.receiver + std::to_string(s) + to_string(d.outcome));
        }
      }
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto base = run(42, false, 1);
  EXPECT_EQ(base, run(42, false, 1));
  EXPECT_EQ(base, run(42, true, 1));   // receiver order does not matter
  EXPECT_EQ(base, run(42, false, 2));  // skipping steps on a link does not shift its state
  EXPECT_NE(base, run(43, false, 1));
}

TEST(Connectivity, OffersAndReceiversFromMessages) {
  FeatureMsg f;
  f.sender = "cav_1";
  f.step = 12;
  f.sender_pose.x_m = 3;
  f.channels = 1;
  f.scales = {1};
  const Offer o = make_offer(f, 9);
  EXPECT_EQ(o.sender, "cav_1");
  EXPECT_EQ(o.capture_step, 12);
  EXPECT_EQ(o.sender_pose.x_m, 3);
  EXPECT_EQ(o.bytes, wire_bytes(f));
  EXPECT_EQ(o.payload_id, 9u);
  WorldMsg w;
  w.vehicles = {{"cav_1", "car", {1, 2, 0, 0, 0}, 0, 4, 2, 1.5, true},
                {"bus", "bus", {}, 0, 12, 2.5, 3, false},
                {"cav_2", "car", {5, 6, 0, 0, 0}, 0, 4, 2, 1.5, true}};
  const auto rs = receivers_of(w);
  ASSERT_EQ(rs.size(), 2u);
  EXPECT_EQ(rs[1].id, "cav_2");
  EXPECT_EQ(rs[1].pose.y_m, 6);
}
