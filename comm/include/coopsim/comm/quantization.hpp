#pragma once
// Quantization of sparse feature values for coopsim_features (messages.hpp layout):
// fp16 (IEEE half, per-channel scale normally 1, larger only when a channel exceeds the
// half range) or int8 (symmetric, per-channel scale = max |v| / 127). Pure C++, no DDS.
#include <cstdint>
#include <vector>

#include "coopsim/comm/messages.hpp"

namespace coopsim::comm {

// IEEE 754 binary16 with round-to-nearest-even; overflow gives inf, tiny values
// subnormals. Exact for every value a half can hold.
uint16_t float_to_half(float value);
float half_to_float(uint16_t half);

// Sets out.channels, quantization, scales, cell_indices and values from `values`
// (cell_indices.size() x channels floats, cell-major). Other fields are untouched.
// A non-finite input value is a coopsim::Error (the sender's bug, never sent).
void quantize_features(const std::vector<uint32_t>& cell_indices, const std::vector<float>& values,
                       uint32_t channels, Quantization kind, FeatureMsg& out);

// The dequantized values of a validated message, cell-major (cells x channels).
std::vector<float> dequantize_features(const FeatureMsg& msg);

}  // namespace coopsim::comm
