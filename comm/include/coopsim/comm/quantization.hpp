#pragma once
// Quantization of sparse feature values for coopsim_features (messages.hpp layout):
// fp16 (IEEE half, per-channel scale normally 1, larger only when a channel exceeds the
// half range) or int8 (symmetric, per-channel scale = max |v| / 127). Pure C++, no DDS.
#include <cstdint>
#include <vector>

#include "coopsim/comm/messages.hpp"
#include "coopsim/common/half_float.hpp"

namespace coopsim::comm {

// fp16 codec: common/half_float.hpp (shared with core_model's SparseMessage).
using coopsim::float_to_half;
using coopsim::half_to_float;

// Sets out.channels, quantization, scales, cell_mask (over out.rows x out.cols, which
// must be set) and values from `values` (cell_indices.size() x channels floats,
// cell-major, cell_indices strictly increasing). Other fields are untouched.
// A non-finite input value is a coopsim::Error (the sender's bug, never sent).
void quantize_features(const std::vector<uint32_t>& cell_indices, const std::vector<float>& values,
                       uint32_t channels, Quantization kind, FeatureMsg& out);

// The dequantized values of a validated message, cell-major (cells x channels).
std::vector<float> dequantize_features(const FeatureMsg& msg);

}  // namespace coopsim::comm
