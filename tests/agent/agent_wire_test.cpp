// The wire adapter takes a received feature message as it came: the values a sender's
// SparseMessage holds come out of to_feature_msg -> from_feature_msg bit for bit (fp16
// bits, int8 values and scales), with no dequantize/requantize round on the way in.
#include "coopsim/agent/agent_wire.hpp"

#include <gtest/gtest.h>

namespace coopsim::agent {
namespace {

core_model::SparseMessage sample(core_model::WireQuant quant) {
  core_model::SparseMessage m;
  m.sender_id = 3;
  m.step = 17;
  m.rows = 8;
  m.cols = 8;
  m.channels = 3;
  m.cell_m = 0.8f;
  m.x_min_m = -3.2f;
  m.y_min_m = -3.2f;
  m.ratio = 0.5f;
  m.quant = quant;
  m.cell_indices = {1, 9, 40, 63};
  std::vector<float> v;
  for (int i = 0; i < 12; ++i) v.push_back(0.1f * static_cast<float>(i) - 0.55f + 1e-4f * i * i);
  m.set_values(v);
  return m;
}

TEST(AgentWire, Fp16FeaturesComeInAsTheySent) {
  const core_model::SparseMessage sent = sample(core_model::WireQuant::kFp16);
  const core_model::SparseMessage got = from_feature_msg(to_feature_msg(sent, "cav_3"), 1003);
  EXPECT_EQ(got.values_fp16, sent.values_fp16);
  EXPECT_EQ(got.cell_indices, sent.cell_indices);
  EXPECT_EQ(got.rows, sent.rows);
  EXPECT_EQ(got.channels, sent.channels);
  EXPECT_EQ(got.sender_id, 1003u);
  EXPECT_EQ(got.values(), sent.values());
}

TEST(AgentWire, Int8FeaturesComeInWithTheSendersScales) {
  const core_model::SparseMessage sent = sample(core_model::WireQuant::kInt8);
  const core_model::SparseMessage got = from_feature_msg(to_feature_msg(sent, "cav_3"), 1003);
  EXPECT_EQ(got.values_int8, sent.values_int8);
  EXPECT_EQ(got.channel_scale, sent.channel_scale);
  EXPECT_EQ(got.values(), sent.values());
}

}  // namespace
}  // namespace coopsim::agent
