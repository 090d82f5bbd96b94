#include "coopsim/comm/quantization.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "coopsim/comm/cell_mask.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::comm {

namespace {
constexpr float kHalfMax = 65504.0f;
}

void quantize_features(const std::vector<uint32_t>& cells, const std::vector<float>& values,
                       uint32_t channels, Quantization kind, FeatureMsg& out) {
  if (channels == 0) throw Error("quantize_features", "channels must be > 0");
  if (values.size() != cells.size() * size_t(channels)) {
    throw Error("quantize_features", "values.size() " + std::to_string(values.size()) +
                                         " != cells x channels " +
                                         std::to_string(cells.size() * size_t(channels)));
  }
  std::vector<float> max_abs(channels, 0.0f);
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      throw Error("quantize_features", "non-finite value at cell " + std::to_string(i / channels) +
                                           " channel " + std::to_string(i % channels));
    }
    float& m = max_abs[i % channels];
    m = std::max(m, std::fabs(values[i]));
  }
  out.channels = channels;
  out.quantization = kind;
  out.cell_mask = encode_cell_mask(cells, uint64_t(out.rows) * out.cols);
  out.scales.assign(channels, 1.0f);
  out.values.resize(values.size() * bytes_per_value(kind));
  for (uint32_t c = 0; c < channels; ++c) {
    if (kind == Quantization::int8) {
      if (max_abs[c] > 0) out.scales[c] = max_abs[c] / 127.0f;
    } else if (max_abs[c] > kHalfMax) {
      out.scales[c] = max_abs[c] / kHalfMax;  // rescale instead of overflowing to inf
    }
  }
  for (size_t i = 0; i < values.size(); ++i) {
    const float v = values[i] / out.scales[i % channels];
    if (kind == Quantization::int8) {
      // |v| <= 127 by the choice of scale; the clamp only absorbs float rounding.
      const long q = std::lround(v);
      out.values[i] = static_cast<uint8_t>(static_cast<int8_t>(std::clamp(q, -127L, 127L)));
    } else {
      const uint16_t h = float_to_half(v);
      out.values[2 * i] = uint8_t(h & 0xFF);  // little-endian on the wire
      out.values[2 * i + 1] = uint8_t(h >> 8);
    }
  }
}

std::vector<float> dequantize_features(const FeatureMsg& m) {
  const size_t n = cell_mask_count(m.cell_mask) * size_t(m.channels);
  if (m.channels == 0 || m.scales.size() != m.channels ||
      m.values.size() != n * bytes_per_value(m.quantization)) {
    throw Error("dequantize_features", "inconsistent lengths (validate the message first)");
  }
  std::vector<float> out(n);
  for (size_t i = 0; i < n; ++i) {
    const float scale = m.scales[i % m.channels];
    if (m.quantization == Quantization::int8) {
      out[i] = float(static_cast<int8_t>(m.values[i])) * scale;
    } else {
      const uint16_t h = uint16_t(m.values[2 * i] | (uint16_t(m.values[2 * i + 1]) << 8));
      out[i] = half_to_float(h) * scale;
    }
  }
  return out;
}

}  // namespace coopsim::comm
