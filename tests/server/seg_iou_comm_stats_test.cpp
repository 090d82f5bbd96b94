#include <gtest/gtest.h>

#include "coopsim/common/error.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/seg_iou.hpp"

using namespace coopsim;
using namespace coopsim::server;

TEST(SegIou, AccumulatesIntersectionsAndUnionsOverFrames) {
  SegIouAccumulator acc;
  // Frame 1 (2 x 4): pred 6 px, GT 4 px, overlap 3 -> I 3, U 7.
  const std::vector<std::uint8_t> p1{1, 1, 1, 1, 1, 1, 0, 0}, g1{0, 0, 0, 255, 9, 1, 1, 0};
  // Frame 2: identical 2-pixel masks -> I 2, U 2.
  const std::vector<std::uint8_t> p2{0, 1, 0, 0, 0, 0, 1, 0};
  acc.add(SegClass::kVehicle, p1, g1);
  acc.add(SegClass::kVehicle, p2, p2);
  const SegIouResult r = acc.result(SegClass::kVehicle);
  EXPECT_TRUE(r.defined);
  EXPECT_EQ(r.intersection_px, 5u);
  EXPECT_EQ(r.union_px, 9u);
  EXPECT_DOUBLE_EQ(r.iou, 5.0 / 9.0);  // not the frame mean (3/7 + 1) / 2
  EXPECT_EQ(r.frames, 2u);
}

TEST(SegIou, ImagesSizesAndEmptyClasses) {
  SegIouAccumulator acc;
  Image a(4, 4, 1, 0), b(4, 4, 1, 0), c(5, 4, 1, 0);
  a.data[0] = b.data[0] = 255;
  acc.add(SegClass::kRoad, a, b);
  EXPECT_DOUBLE_EQ(acc.result(SegClass::kRoad).iou, 1.0);
  try {
    acc.add(SegClass::kRoad, a, c);
    FAIL() << "no error for 4x4 vs 5x4";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("road"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("4x4x1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(
      acc.add(SegClass::kRoad, std::vector<std::uint8_t>(20), std::vector<std::uint8_t>(20)),
      Error);  // a different size than earlier frames
  acc.add(SegClass::kLane, Image(4, 4, 1, 0), Image(4, 4, 1, 0));
  EXPECT_FALSE(acc.result(SegClass::kLane).defined);
  EXPECT_EQ(acc.result(SegClass::kLane).iou, 0.0);
  EXPECT_FALSE(acc.result(SegClass::kVehicle).defined);
  EXPECT_EQ(acc.result(SegClass::kVehicle).reason, "no masks scored");
}

TEST(CommStats, PercentilesInterpolateLikeNumpy) {
  StreamingStats s;
  for (int i = 100; i >= 1; --i) s.add(i);  // out of order on purpose
  const StatsSummary m = s.summary();
  EXPECT_EQ(m.count, 100u);
  EXPECT_DOUBLE_EQ(m.total, 5050);
  EXPECT_DOUBLE_EQ(m.mean, 50.5);
  EXPECT_DOUBLE_EQ(m.min, 1);
  EXPECT_DOUBLE_EQ(m.max, 100);
  EXPECT_DOUBLE_EQ(m.p50, 50.5);  // numpy.percentile(range(1, 101), 50)
  EXPECT_NEAR(m.p95, 95.05, 1e-9);
  EXPECT_NEAR(m.p99, 99.01, 1e-9);
  EXPECT_THROW(s.add(std::nan("")), Error);
  EXPECT_THROW(s.percentile(101), Error);
  const StatsSummary empty = StreamingStats().summary();
  EXPECT_EQ(empty.count, 0u);
  EXPECT_EQ(empty.mean, 0.0);
}

TEST(CommStats, BytesPerMessageLinkAndFrame) {
  ByteStats b;
  b.add_message("1->0", 0, 100);
  b.add_message("1->0", 1, 200);
  b.add_message("2->0", 0, 300);
  EXPECT_EQ(b.messages(), 3u);
  EXPECT_DOUBLE_EQ(b.per_message().mean, 200);
  EXPECT_DOUBLE_EQ(b.per_message().p50, 200);
  const auto links = b.per_link();
  ASSERT_EQ(links.size(), 2u);
  EXPECT_DOUBLE_EQ(links.at("1->0").total, 300);
  EXPECT_DOUBLE_EQ(links.at("2->0").max, 300);
  const StatsSummary f = b.per_frame();  // frame totals 400 and 200
  EXPECT_EQ(f.count, 2u);
  EXPECT_DOUBLE_EQ(f.mean, 300);
  EXPECT_DOUBLE_EQ(f.max, 400);
  EXPECT_DOUBLE_EQ(f.total, 600);
}
