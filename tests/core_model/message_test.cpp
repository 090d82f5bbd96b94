#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/message.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {
SparseMessage make_message(WireQuant q, std::uint16_t rows, std::uint16_t cols, int points,
                           std::vector<float>* values_out) {
  SparseMessage m;
  m.sender_id = 7;
  m.step = 1234567890123ull;
  m.sender_pose.x_m = 12.5;
  m.sender_pose.yaw_rad = -1.25;
  m.rows = rows, m.cols = cols, m.channels = 16;
  m.x_min_m = -51.2f, m.y_min_m = -51.2f, m.cell_m = 1.6f, m.ratio = 0.81f;
  m.quant = q;
  std::mt19937 rng(3);
  const std::uint32_t cells = static_cast<std::uint32_t>(rows) * cols;
  for (int i = 0; i < points; ++i)
    m.cell_indices.push_back(
        static_cast<std::uint32_t>((static_cast<std::uint64_t>(i) * cells) / points));
  std::uniform_real_distribution<float> u(-40.0f, 40.0f);
  std::vector<float> v(static_cast<size_t>(points) * m.channels);
  for (float& x : v) x = u(rng);
  v[0] = 0.0f, v[1] = 1e-6f, v[2] = -65504.0f;  // zero, subnormal, fp16 max
  m.set_values(v);
  *values_out = v;
  return m;
}
}  // namespace

TEST(Fp16, KnownBitPatternsAndRoundingToEven) {
  EXPECT_EQ(float_to_half(1.0f), 0x3c00);
  EXPECT_EQ(float_to_half(-2.0f), 0xc000);
  EXPECT_EQ(float_to_half(65504.0f), 0x7bff);
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -24)), 0x0001);             // smallest subnormal
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(1.0f, -11)), 0x3c00);      // tie -> even
  EXPECT_EQ(float_to_half(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3c02);  // tie -> even (up)
  for (std::uint32_t h = 0; h < 0x7c00; ++h)  // every finite positive half round-trips
    ASSERT_EQ(float_to_half(half_to_float(static_cast<std::uint16_t>(h))), h);
}

TEST(SparseMessage, Fp16ValuesWithinTheBound) {
  std::vector<float> v;
  const SparseMessage m = make_message(WireQuant::kFp16, 64, 64, 3318, &v);
  EXPECT_EQ(m.values_fp16.size(), 3318u * 16);
  const std::vector<float> back = m.values();
  ASSERT_EQ(back.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    const float bound = std::fabs(v[i]) >= std::ldexp(1.0f, -14) ? std::ldexp(std::fabs(v[i]), -11)
                                                                 : std::ldexp(1.0f, -25);
    ASSERT_LE(std::fabs(back[i] - v[i]), bound) << i;
  }
}

TEST(SparseMessage, Int8ValuesWithinHalfAScaleStep) {
  std::vector<float> v;
  const SparseMessage m = make_message(WireQuant::kInt8, 300, 300, 5000, &v);
  ASSERT_EQ(m.channel_scale.size(), 16u);
  const std::vector<float> back = m.values();
  for (size_t i = 0; i < v.size(); ++i)
    ASSERT_LE(std::fabs(back[i] - v[i]), 0.5f * m.channel_scale[i % 16] * 1.0001f) << i;
}

TEST(SparseMessage, InconsistentMessagesAndHugeValuesAreRefused) {
  std::vector<float> v;
  const SparseMessage m = make_message(WireQuant::kFp16, 64, 64, 100, &v);
  EXPECT_NO_THROW(m.validate("test"));
  SparseMessage bad_index = m;  // past rows x cols
  bad_index.cell_indices.back() = 64 * 64;
  EXPECT_THROW(bad_index.validate("test"), Error);
  SparseMessage short_values = m;
  short_values.values_fp16.pop_back();
  EXPECT_THROW(short_values.validate("test"), Error);
  SparseMessage big = m;
  std::vector<float> huge(v.size(), 1e6f);
  EXPECT_THROW(big.set_values(huge), Error);  // beyond fp16: refused, not clamped
}
