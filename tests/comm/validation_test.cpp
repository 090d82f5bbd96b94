// validate() and wire_bytes() without DDS: window edges, quantization lengths, every
// topic's checks, and hand-computed XCDR1 sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coopsim/comm/validation.hpp"
#include "coopsim/common/error.hpp"
#include "test_messages.hpp"

using namespace coopsim::comm;
using namespace coopsim::comm::testing;

namespace {
const double kNan = std::numeric_limits<double>::quiet_NaN();
}

TEST(CommValidation, StepWindowEdges) {
  ValidationLimits l;
  l.max_age_steps = 5;
  l.max_future_steps = 1;
  const ValidationContext ctx{100, nullptr};
  EXPECT_FALSE(validate(make_features("a", 95, 4), ctx, l));
  EXPECT_EQ(validate(make_features("a", 94, 4), ctx, l), DropReason::stale_step);
  EXPECT_FALSE(validate(make_features("a", 101, 4), ctx, l));
  EXPECT_EQ(validate(make_features("a", 102, 4), ctx, l), DropReason::future_step);
}

TEST(CommValidation, QuantizationKindSetsTheValueLength) {
  const ValidationContext ctx{10, nullptr};
  FeatureMsg m = make_features("a", 10, 6, 4);
  m.quantization = Quantization::int8;  // 1 byte per value: 6 x 4 expected, 48 present
  EXPECT_EQ(validate(m, ctx), DropReason::bad_lengths);
  m.values.resize(24);
  EXPECT_FALSE(validate(m, ctx));  // int8 bytes are always finite
  m.sampling_ratio = 1.5f;
  EXPECT_EQ(validate(m, ctx), DropReason::bad_meta);
  m.sampling_ratio = std::nanf("");
  EXPECT_EQ(validate(m, ctx), DropReason::non_finite);
  m.sampling_ratio = 0.5f;
  m.sender_pose.yaw_rad = kNan;
  EXPECT_EQ(validate(m, ctx), DropReason::non_finite);
  m.sender_pose.yaw_rad = 0;
  m.cell_m = 0.0;
  EXPECT_EQ(validate(m, ctx), DropReason::bad_meta);
  m.cell_m = 0.4;
  m.channels = 0;
  EXPECT_EQ(validate(m, ctx), DropReason::bad_meta);
  m.channels = 4;
  std::vector<uint32_t> cells = decode_cell_mask(m.cell_mask, 256 * 256);
  cells.back() = m.rows * m.cols - 1;  // last cell of the grid is inside
  m.cell_mask = encode_cell_mask(cells, 256 * 256);
  EXPECT_FALSE(validate(m, ctx));
}

TEST(CommValidation, MalformedCellMaskIsACountedDropWithItsReason) {
  const ValidationContext ctx{10, nullptr};
  FeatureMsg m = make_features("a", 10, 6, 4);
  ASSERT_FALSE(validate(m, ctx));
  FeatureMsg extra = m;         // one set bit more than value rows: popcount != values / channels
  extra.cell_mask[0] |= 0x02u;  // cell 1 (make_features sends cells 0, 7919, ...)
  ASSERT_EQ(cell_mask_count(extra.cell_mask), 7u);
  EXPECT_EQ(validate(extra, ctx), DropReason::bad_lengths);
  FeatureMsg fewer = m;  // one bit cleared: 5 cells for 6 x 4 values
  const uint32_t first = decode_cell_mask(m.cell_mask, 256 * 256).front();
  fewer.cell_mask[first / 8] &= static_cast<uint8_t>(~(1u << (first % 8)));
  EXPECT_EQ(validate(fewer, ctx), DropReason::bad_lengths);
  FeatureMsg short_mask = m;  // not ceil(rows * cols / 8) bytes
  short_mask.cell_mask.pop_back();
  EXPECT_EQ(validate(short_mask, ctx), DropReason::bad_lengths);
  FeatureMsg past = m;  // 255 x 255 = 65025 cells: bit 1 of the last byte is cell 65025
  past.rows = past.cols = 255;
  past.cell_mask = encode_cell_mask({0, 1, 2, 3, 4, 65024}, 255 * 255);
  EXPECT_FALSE(validate(past, ctx));  // the last cell itself is fine
  past.cell_mask.back() |= 0x02u;
  EXPECT_EQ(validate(past, ctx), DropReason::index_out_of_range);
  EXPECT_STREQ(to_string(*check_cell_mask(past.cell_mask, 255 * 255)),
               "cell mask has a bit set past rows * cols");
  EXPECT_THROW(decode_cell_mask(past.cell_mask, 255 * 255), coopsim::Error);
  EXPECT_THROW(decode_cell_mask(short_mask.cell_mask, 256 * 256), coopsim::Error);
}

TEST(CommValidation, OtherTopics) {
  const std::set<std::string> known = {"cav_1"};
  const ValidationContext ctx{10, &known};
  WorldMsg w;
  w.step = 10;
  w.vehicles.push_back({"v", "car", {}, 1, 4, 2, 1.5, false});
  EXPECT_FALSE(validate(w, ctx));
  w.vehicles[0].speed_mps = kNan;
  EXPECT_EQ(validate(w, ctx), DropReason::non_finite);
  w.vehicles[0] = {"", "car", {}, 1, 4, 2, 1.5, false};
  EXPECT_EQ(validate(w, ctx), DropReason::bad_id);

  PerceptionMsg p;
  p.agent = "cav_1";
  p.step = 10;
  p.segmentation = {{0, 2, 3, {1, 2, 3}}};  // sums to 6 = 2 x 3
  EXPECT_FALSE(validate(p, ctx));
  p.segmentation[0].runs = {1, 2};
  EXPECT_EQ(validate(p, ctx), DropReason::bad_lengths);
  p.agent = "cav_9";
  EXPECT_EQ(validate(p, ctx), DropReason::unknown_sender);

  EXPECT_FALSE(validate(ControlMsg{"cav_1", 10, 5.0}, ctx));
  EXPECT_EQ(validate(ControlMsg{"cav_1", 10, kNan}, ctx), DropReason::non_finite);
  EXPECT_EQ(validate(ReadyMsg{"cav_1", 11}, ctx), DropReason::future_step);
  EXPECT_EQ(validate(ReadyMsg{std::string(kMaxIdChars + 1, 'x'), 10}, ctx), DropReason::bad_id);

  PointsMsg pts;
  pts.agent = "cav_1";
  pts.step = 10;
  pts.x_m = {1, 2};
  pts.y_m = {1, 2};
  pts.z_m = {1};
  EXPECT_EQ(validate(pts, ctx), DropReason::bad_lengths);
  pts.z_m = {1, std::nanf("")};
  EXPECT_EQ(validate(pts, ctx), DropReason::non_finite);

  BoxesMsg b{"cav_1", 10, {}, {{0, 0, 0, 4, 2, 1.5f, 0, 0.5f}}};
  EXPECT_FALSE(validate(b, ctx));
  b.boxes[0].score = std::nanf("");
  EXPECT_EQ(validate(b, ctx), DropReason::non_finite);
}

TEST(CommValidation, WireBytesHandComputed) {
  // "cav_1", 2 cells x 3 channels fp16: header 4; string 4+6 -> 10; step aligned to 16,
  // +8 -> 24; pose 40 -> 64; rows, cols -> 72; three doubles -> 96; channels, ratio,
  // octet -> 105; scales aligned 108 + 4 + 12 -> 124; cell mask of 256 x 256 bits
  // 4 + 8192 -> 8320; values 4 + 12 -> 8336; total 4 + 8336.
  FeatureMsg m = make_features("cav_1", 1, 2, 3);
  EXPECT_EQ(wire_bytes(m), 8340u);
  // Ready "ab": 4 + (4 + 3 -> 7, step aligned 8 + 8 -> 16) = 20.
  EXPECT_EQ(wire_bytes(ReadyMsg{"ab", 1}), 20u);
  // 2944 cells x 16 channels, the benchmark message: up to the octet 105 as above;
  // scales 108 + 4 + 64 -> 176; mask 4 + 8192 -> 8372; values 4 + 94208 -> 102584
  // (uint32 indices were 11,776 B where the mask is 8,192 B).
  EXPECT_EQ(wire_bytes(make_features("cav_1", 1, 2944, 16)), 4u + 102584u);
}

TEST(CommValidation, DropCountersNameEveryReason) {
  DropCounters d;
  for (size_t i = 0; i < kDropReasonCount; ++i) {
    for (size_t k = 0; k <= i; ++k) d.add(static_cast<DropReason>(i));
  }
  EXPECT_EQ(d.oversized, 1u);
  EXPECT_EQ(d.non_finite, kDropReasonCount);
  EXPECT_EQ(d.get(DropReason::stale_step), 4u);
  EXPECT_EQ(d.total(), kDropReasonCount * (kDropReasonCount + 1) / 2);
  EXPECT_STREQ(to_string(DropReason::index_out_of_range), "index_out_of_range");
}
