#pragma once
// Test helpers: sample messages with every field set, and field-by-field comparison.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/comm/cell_mask.hpp"
#include "coopsim/comm/messages.hpp"
#include "coopsim/comm/participant.hpp"

namespace coopsim::comm::testing {

// Each test uses its own DDS domain id so parallel ctest runs never cross-talk, and the
// suite's domain tag keeps it apart from other suites on the same machine.
constexpr const char* kTestTag = "coopsim-comm-tests";
inline ParticipantConfig domain(uint32_t id) {
  ParticipantConfig c;
  c.domain_id = id;
  c.domain_tag = kTestTag;
  return c;
}

// A feature message of `cells` cells x `channels` fp16 values with deterministic,
// distinct contents (8 KB of cell mask + cells * 2 * channels bytes).
inline FeatureMsg make_features(const std::string& sender, int64_t step, uint32_t cells,
                                uint32_t channels = 16) {
  FeatureMsg m;
  m.sender = sender;
  m.step = step;
  m.sender_pose = {10.5, -3.25, 0.5, 0.75, -0.01};
  m.rows = 256;
  m.cols = 256;
  m.cell_m = 0.4;
  m.origin_x_m = -51.2;
  m.origin_y_m = -51.2;
  m.channels = channels;
  m.sampling_ratio = 0.81f;
  m.quantization = Quantization::fp16;
  for (uint32_t c = 0; c < channels; ++c) m.scales.push_back(0.5f + 0.25f * c);
  // k * 7919 mod 2^16 is a permutation (7919 is odd): `cells` distinct cells spread
  // over the grid, sorted for the bitmask.
  std::vector<uint32_t> idx;
  for (uint32_t k = 0; k < cells; ++k) idx.push_back((k * 7919u) % (256u * 256u));
  std::sort(idx.begin(), idx.end());
  m.cell_mask = encode_cell_mask(idx, 256u * 256u);
  m.values.resize(size_t(cells) * channels * 2);
  // fp16 0x3C00 = 1.0 with varying mantissa bits: all finite.
  for (size_t i = 0; i < m.values.size(); i += 2) {
    m.values[i] = static_cast<uint8_t>(i * 31 + step);
    m.values[i + 1] = static_cast<uint8_t>(0x38 + (i / 2) % 4);
  }
  return m;
}

inline void expect_pose_eq(const WirePose& a, const WirePose& b) {
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_EQ(a.yaw_rad, b.yaw_rad);
  EXPECT_EQ(a.pitch_rad, b.pitch_rad);
}

inline void expect_features_eq(const FeatureMsg& a, const FeatureMsg& b) {
  EXPECT_EQ(a.sender, b.sender);
  EXPECT_EQ(a.step, b.step);
  expect_pose_eq(a.sender_pose, b.sender_pose);
  EXPECT_EQ(a.rows, b.rows);
  EXPECT_EQ(a.cols, b.cols);
  EXPECT_EQ(a.cell_m, b.cell_m);
  EXPECT_EQ(a.origin_x_m, b.origin_x_m);
  EXPECT_EQ(a.origin_y_m, b.origin_y_m);
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_EQ(a.sampling_ratio, b.sampling_ratio);
  EXPECT_EQ(a.quantization, b.quantization);
  EXPECT_EQ(a.scales, b.scales);
  EXPECT_EQ(a.cell_mask, b.cell_mask);
  EXPECT_EQ(a.values, b.values);
}

inline void expect_box_eq(const WireBox& a, const WireBox& b) {
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_EQ(a.l_m, b.l_m);
  EXPECT_EQ(a.w_m, b.w_m);
  EXPECT_EQ(a.h_m, b.h_m);
  EXPECT_EQ(a.yaw_rad, b.yaw_rad);
  EXPECT_EQ(a.score, b.score);
}

}  // namespace coopsim::comm::testing
