// fp16 / int8 quantization of feature values: exact known encodings, round-trip error
// bounds, and the wire layout validate() expects.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coopsim/comm/quantization.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/common/error.hpp"

using namespace coopsim::comm;

TEST(CommQuantization, HalfKnownEncodings) {
  EXPECT_EQ(float_to_half(0.0f), 0x0000);
  EXPECT_EQ(float_to_half(-0.0f), 0x8000);
  EXPECT_EQ(float_to_half(1.0f), 0x3C00);
  EXPECT_EQ(float_to_half(-2.0f), 0xC000);
  EXPECT_EQ(float_to_half(0.5f), 0x3800);
  EXPECT_EQ(float_to_half(65504.0f), 0x7BFF);                      // largest half
  EXPECT_EQ(float_to_half(65520.0f), 0x7C00);                      // ties to even: inf
  EXPECT_EQ(float_to_half(1e6f), 0x7C00);                          // overflow: inf
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -14)), 0x0400);         // smallest normal
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -24)), 0x0001);         // smallest subnormal
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -25)), 0x0000);         // tie to even: zero
  EXPECT_EQ(float_to_half(std::ldexp(3.0f, -25)), 0x0002);         // 1.5 ulp: tie to even 2
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(1.0f, -11)), 0x3C00);  // tie to even
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(3.0f, -11)), 0x3C02);  // tie to even
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::infinity()), 0x7C00);
  EXPECT_TRUE(std::isnan(half_to_float(float_to_half(std::nanf("")))));
  EXPECT_EQ(half_to_float(0x3C00), 1.0f);
  EXPECT_EQ(half_to_float(0xC000), -2.0f);
  EXPECT_EQ(half_to_float(0x7BFF), 65504.0f);
  EXPECT_EQ(half_to_float(0x0001), std::ldexp(1.0f, -24));
  EXPECT_TRUE(std::isinf(half_to_float(0x7C00)));
  // Every finite half survives half -> float -> half exactly.
  for (uint32_t h = 0; h < 0x10000; ++h) {
    if ((h & 0x7C00) == 0x7C00) continue;
    ASSERT_EQ(float_to_half(half_to_float(uint16_t(h))), h) << h;
  }
}

TEST(CommQuantization, Fp16RoundTripWithinHalfPrecision) {
  const std::vector<uint32_t> cells = {0, 5, 65535};
  const std::vector<float> v = {0.1f, -3.5f, 1000.25f, 1e-3f, 2.0f, -0.75f};
  FeatureMsg m;
  m.rows = m.cols = 256;
  m.sender = "a";
  m.cell_m = 0.4;
  quantize_features(cells, v, 2, Quantization::fp16, m);
  EXPECT_EQ(m.values.size(), 12u);
  EXPECT_EQ(m.scales, std::vector<float>({1.0f, 1.0f}));
  EXPECT_FALSE(validate(m, ValidationContext{0, nullptr}));
  const auto back = dequantize_features(m);
  ASSERT_EQ(back.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_NEAR(back[i], v[i], std::fabs(v[i]) * std::ldexp(1.0, -11)) << i;
  }
  // A channel beyond the half range is rescaled, not overflowed.
  quantize_features({1}, {1e6f}, 1, Quantization::fp16, m);
  EXPECT_FLOAT_EQ(m.scales[0], 1e6f / 65504.0f);
  EXPECT_NEAR(dequantize_features(m)[0], 1e6f, 1e6f * std::ldexp(1.0, -10));
}

TEST(CommQuantization, Int8RoundTripWithinHalfAStep) {
  const std::vector<uint32_t> cells = {3, 4};
  // Cell-major, 3 channels: cell 3 = (12.7, -1, 0), cell 4 = (-6.3, 0.05, 0).
  const std::vector<float> v = {12.7f, -1.0f, 0.0f, -6.3f, 0.05f, 0.0f};
  FeatureMsg m;
  m.rows = m.cols = 8;
  quantize_features(cells, v, 3, Quantization::int8, m);
  EXPECT_EQ(m.values.size(), 6u);
  EXPECT_FLOAT_EQ(m.scales[0], 0.1f);           // 12.7 / 127
  EXPECT_FLOAT_EQ(m.scales[1], 1.0f / 127.0f);  // 1 / 127
  EXPECT_FLOAT_EQ(m.scales[2], 1.0f);           // all-zero channel
  EXPECT_EQ(static_cast<int8_t>(m.values[0]), 127);
  EXPECT_EQ(static_cast<int8_t>(m.values[1]), -127);
  EXPECT_EQ(static_cast<int8_t>(m.values[2]), 0);
  EXPECT_EQ(static_cast<int8_t>(m.values[3]), -63);  // -6.3 / 0.1
  EXPECT_EQ(static_cast<int8_t>(m.values[4]), 6);    // 0.05 * 127 = 6.35
  const auto back = dequantize_features(m);
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_NEAR(back[i], v[i], m.scales[i % 3] / 2 + 1e-6f) << i;
  }
}

TEST(CommQuantization, BadInputIsAnError) {
  FeatureMsg m;
  EXPECT_THROW(quantize_features({1, 2}, {1.0f}, 1, Quantization::fp16, m), coopsim::Error);
  EXPECT_THROW(quantize_features({1}, {std::nanf("")}, 1, Quantization::int8, m), coopsim::Error);
  EXPECT_THROW(quantize_features({1}, {1.0f}, 0, Quantization::int8, m), coopsim::Error);
  m.channels = 2;
  m.scales = {1.0f};
  EXPECT_THROW(dequantize_features(m), coopsim::Error);
}
