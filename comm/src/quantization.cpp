#include "coopsim/comm/quantization.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "coopsim/common/error.hpp"

namespace coopsim::comm {

namespace {
constexpr float kHalfMax = 65504.0f;
}

uint16_t float_to_half(float value) {
  uint32_t f;
  std::memcpy(&f, &value, 4);
  const uint32_t sign = (f >> 16) & 0x8000u;
  const uint32_t abs = f & 0x7FFFFFFFu;
  if (abs > 0x7F800000u) return uint16_t(sign | 0x7E00u);   // NaN stays NaN
  if (abs >= 0x47800000u) return uint16_t(sign | 0x7C00u);  // >= 65536: inf
  if (abs < 0x38800000u) {
    // Subnormal half (or zero): value = m * 2^-24, rounded to nearest even.
    if (abs < 0x33000000u) return uint16_t(sign);  // below half the smallest subnormal
    const uint32_t exp = abs >> 23;
    const uint32_t mant = (abs & 0x7FFFFFu) | 0x800000u;
    // value = mant * 2^(exp - 150) = mant * 2^(exp - 126) units of 2^-24, exp in
    // [102, 112], so the 24-bit mantissa shifts right by 14..24 bits.
    const uint32_t shift = 126 - exp;
    const uint32_t q = mant >> shift;
    const uint32_t rem = mant & ((1u << shift) - 1);
    const uint32_t half_point = 1u << (shift - 1);
    uint32_t h = q + ((rem > half_point || (rem == half_point && (q & 1))) ? 1 : 0);
    return uint16_t(sign | h);
  }
  // Normal: rebias exponent (127 -> 15) and round the 23-bit mantissa to 10 bits.
  uint32_t h = ((abs >> 13) - ((127 - 15) << 10));
  const uint32_t rem = abs & 0x1FFFu;
  if (rem > 0x1000u || (rem == 0x1000u && (h & 1))) ++h;  // may carry into inf: correct
  return uint16_t(sign | h);
}

float half_to_float(uint16_t half) {
  const uint32_t sign = uint32_t(half & 0x8000u) << 16;
  const uint32_t exp = (half >> 10) & 0x1Fu;
  const uint32_t mant = half & 0x3FFu;
  float out;
  if (exp == 0) {
    out = std::ldexp(float(mant), -24);  // zero or subnormal
    return sign ? -out : out;
  }
  uint32_t f =
      exp == 31 ? (sign | 0x7F800000u | (mant << 13)) : (sign | ((exp + 112) << 23) | (mant << 13));
  std::memcpy(&out, &f, 4);
  return out;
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
  out.cell_indices = cells;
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
  const size_t n = m.cell_indices.size() * size_t(m.channels);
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
