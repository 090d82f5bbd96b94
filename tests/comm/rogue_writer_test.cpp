// A rogue writer on the real DDS features topic publishes malformed samples between
// valid ones: each bad one is dropped and counted under its reason, logged once per
// sender, and the valid ones still arrive, in order.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "coopsim/comm/inbox.hpp"
#include "test_messages.hpp"

using namespace coopsim::comm;
using namespace coopsim::comm::testing;
using namespace std::chrono_literals;

namespace {

size_t count_lines(const std::string& s) {
  size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

}  // namespace

TEST(CommRogueWriter, MalformedFeaturesAreDroppedPerReasonValidOnesArrive) {
  std::ostringstream log;
  auto previous = spdlog::default_logger();
  spdlog::set_default_logger(std::make_shared<spdlog::logger>(
      "test", std::make_shared<spdlog::sinks::ostream_sink_st>(log)));

  ParticipantConfig cfg = domain(120);
  Participant a(cfg), b(cfg);
  ValidationLimits limits;
  limits.max_age_steps = 3;
  limits.max_bytes = 200 * 1024;
  Inbox<FeatureMsg> inbox(b, limits, "cav_0");
  Writer<FeatureMsg> rogue(a);
  ASSERT_TRUE(rogue.wait_for_readers(1, 5s));
  ASSERT_TRUE(inbox.wait_for_writers(1, 5s));

  WorldMsg world;
  world.step = 10;
  world.vehicles = {{"cav_0", "car", {}, 0, 4, 2, 1.5, true},
                    {"cav_1", "car", {}, 0, 4, 2, 1.5, true},
                    {"truck", "truck", {}, 0, 8, 2.5, 3, false}};
  const std::set<std::string> known = cav_ids(world);
  const ValidationContext ctx{10, &known};
  const float nan = std::numeric_limits<float>::quiet_NaN();

  std::vector<FeatureMsg> sent;
  auto valid = [&](int64_t step) { return make_features("cav_1", step, 50); };
  auto bad = [&](auto mutate) {
    FeatureMsg m = make_features("cav_1", 10, 50);
    mutate(m);
    return m;
  };
  sent.push_back(valid(10));
  sent.push_back(bad([](FeatureMsg& m) { m.values.resize(m.values.size() - 3); }));
  sent.push_back(bad([](FeatureMsg& m) { m.scales.push_back(1.0f); }));
  sent.push_back(valid(9));
  sent.push_back(bad([](FeatureMsg& m) {  // a 255 x 255 grid's mask with a bit past it
    m.rows = m.cols = 255;
    m.cell_mask.resize(cell_mask_bytes(255 * 255));
    m.cell_mask.back() |= 0x80;
  }));
  sent.push_back(bad([nan](FeatureMsg& m) { m.scales[3] = nan; }));
  sent.push_back(bad([](FeatureMsg& m) { m.values[41] = 0x7C; }));  // fp16 +inf
  sent.push_back(valid(8));
  sent.push_back(make_features("cav_1", 10, 7000));  // 7000 x 32 B + 8 KB = 232 KB > 200 KB
  sent.push_back(bad([](FeatureMsg& m) { m.sender = "truck"; }));  // not a CAV
  sent.push_back(bad([](FeatureMsg& m) { m.step = 11; }));
  sent.push_back(bad([](FeatureMsg& m) { m.step = 6; }));
  sent.push_back(bad([](FeatureMsg& m) { m.rows = 0; }));
  sent.push_back(bad([](FeatureMsg& m) { m.quantization = static_cast<Quantization>(7); }));
  sent.push_back(bad([](FeatureMsg& m) { m.sender = ""; }));
  sent.push_back(valid(7));

  std::vector<FeatureMsg> got;
  for (const auto& m : sent) {
    const uint64_t before = inbox.accepted() + inbox.drops().total();
    rogue.write(m);
    // Take after every write, as a receiver does each step: keep-last history per
    // sender would otherwise hold only the newest few of a burst.
    const auto deadline = Clock::now() + 3s;
    while (inbox.accepted() + inbox.drops().total() == before && Clock::now() < deadline) {
      inbox.wait(50ms);
      inbox.take_valid(ctx, got);
    }
  }
  spdlog::set_default_logger(previous);

  ASSERT_EQ(got.size(), 4u);
  EXPECT_EQ(got[0].step, 10);
  EXPECT_EQ(got[1].step, 9);
  EXPECT_EQ(got[2].step, 8);
  EXPECT_EQ(got[3].step, 7);
  expect_features_eq(got[3], valid(7));
  const DropCounters& d = inbox.drops();
  EXPECT_EQ(d.bad_lengths, 2u);
  EXPECT_EQ(d.index_out_of_range, 1u);
  EXPECT_EQ(d.non_finite, 2u);
  EXPECT_EQ(d.oversized, 1u);
  EXPECT_EQ(d.unknown_sender, 1u);
  EXPECT_EQ(d.future_step, 1u);
  EXPECT_EQ(d.stale_step, 1u);
  EXPECT_EQ(d.bad_meta, 2u);
  EXPECT_EQ(d.bad_id, 1u);
  EXPECT_EQ(d.total(), 12u);
  // Logged once per sender: cav_1, truck and the empty id.
  EXPECT_EQ(count_lines(log.str()), 3u) << log.str();
  EXPECT_NE(log.str().find("'truck' (unknown_sender"), std::string::npos) << log.str();
}

TEST(CommRogueWriter, RandomMalformedLengthsNeverStallTheReceiver) {
  ParticipantConfig cfg = domain(121);
  Participant a(cfg), b(cfg);
  auto quiet = spdlog::default_logger()->level();
  spdlog::set_level(spdlog::level::off);
  Inbox<FeatureMsg> inbox(b);
  Writer<FeatureMsg> rogue(a);
  ASSERT_TRUE(rogue.wait_for_readers(1, 5s));
  ASSERT_TRUE(inbox.wait_for_writers(1, 5s));
  const ValidationContext ctx{100, nullptr};

  uint64_t rng = 12345;
  auto next = [&rng](uint64_t n) {  // xorshift: a fixed sequence of random lengths
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return rng % n;
  };
  std::vector<FeatureMsg> got;
  size_t sent_valid = 0, sent_bad = 0;
  for (int i = 0; i < 60; ++i) {
    FeatureMsg m = make_features("cav_" + std::to_string(i % 5), 100, 1 + next(40));
    const bool make_bad = i % 3 != 0;
    if (make_bad) {
      const size_t expect = m.values.size();
      size_t len = next(2 * expect + 8);
      if (len == expect) ++len;
      m.values.resize(len, 0x11);
      ++sent_bad;
    } else {
      ++sent_valid;
    }
    const uint64_t before = inbox.accepted() + inbox.drops().total();
    rogue.write(m);
    const auto deadline = Clock::now() + 3s;
    while (inbox.accepted() + inbox.drops().total() == before && Clock::now() < deadline) {
      inbox.wait(50ms);
      inbox.take_valid(ctx, got);
    }
  }
  spdlog::set_level(quiet);
  EXPECT_EQ(got.size(), sent_valid);
  EXPECT_EQ(inbox.drops().bad_lengths, sent_bad);
  EXPECT_EQ(inbox.drops().total(), sent_bad);
}
