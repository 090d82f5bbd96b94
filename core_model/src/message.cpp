#include "coopsim/core_model/message.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "coopsim/common/error.hpp"

namespace coopsim::core_model {

std::uint16_t float_to_half(float f) {
  std::uint32_t x;
  std::memcpy(&x, &f, 4);
  const std::uint32_t sign = (x >> 16) & 0x8000u;
  const std::uint32_t exp = (x >> 23) & 0xffu;
  std::uint32_t mant = x & 0x7fffffu;
  if (exp == 0xffu) return static_cast<std::uint16_t>(sign | 0x7c00u | (mant ? 0x200u : 0u));
  const int e = static_cast<int>(exp) - 127 + 15;
  if (e >= 31) return static_cast<std::uint16_t>(sign | 0x7c00u);  // overflow -> inf
  if (e <= 0) {
    if (e < -10) return static_cast<std::uint16_t>(sign);  // below half the smallest subnormal
    mant |= 0x800000u;
    const int shift = 14 - e;  // 24-bit mantissa -> subnormal 10-bit field
    std::uint32_t h = mant >> shift;
    const std::uint32_t rem = mant & ((1u << shift) - 1), half = 1u << (shift - 1);
    if (rem > half || (rem == half && (h & 1u))) ++h;
    return static_cast<std::uint16_t>(sign | h);
  }
  std::uint32_t h = (static_cast<std::uint32_t>(e) << 10) | (mant >> 13);
  const std::uint32_t rem = mant & 0x1fffu;
  if (rem > 0x1000u || (rem == 0x1000u && (h & 1u))) ++h;  // may carry into the exponent: ok
  return static_cast<std::uint16_t>(sign | h);
}

float half_to_float(std::uint16_t h) {
  const std::uint32_t sign = (h & 0x8000u) << 16;
  const std::uint32_t exp = (h >> 10) & 0x1fu, mant = h & 0x3ffu;
  float out;
  if (exp == 0) {
    out = std::ldexp(static_cast<float>(mant), -24);
    if (sign) out = -out;
    return out;
  }
  std::uint32_t x = exp == 31 ? (sign | 0x7f800000u | (mant << 13))
                              : (sign | ((exp - 15 + 127) << 23) | (mant << 13));
  std::memcpy(&out, &x, 4);
  return out;
}

void SparseMessage::set_values(const std::vector<float>& v) {
  values_fp16.clear();
  values_int8.clear();
  channel_scale.clear();
  if (v.size() != points() * channels)
    throw Error("SparseMessage::set_values", "expected points x channels values");
  if (quant == WireQuant::kFp16) {
    values_fp16.resize(v.size());
    for (size_t i = 0; i < v.size(); ++i) {
      if (!(std::fabs(v[i]) <= 65504.0f))
        throw Error("SparseMessage::set_values",
                    "value " + std::to_string(v[i]) + " not representable in fp16 (use int8)");
      values_fp16[i] = float_to_half(v[i]);
    }
    return;
  }
  channel_scale.assign(channels, 0.0f);
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) throw Error("SparseMessage::set_values", "non-finite value");
    float& s = channel_scale[i % channels];
    s = std::max(s, std::fabs(v[i]));
  }
  for (float& s : channel_scale) s /= 127.0f;
  values_int8.resize(v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    const float s = channel_scale[i % channels];
    values_int8[i] = s > 0 ? static_cast<std::int8_t>(std::lround(v[i] / s)) : 0;
  }
}

std::vector<float> SparseMessage::values() const {
  std::vector<float> v;
  if (quant == WireQuant::kFp16) {
    v.resize(values_fp16.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = half_to_float(values_fp16[i]);
  } else {
    v.resize(values_int8.size());
    for (size_t i = 0; i < v.size(); ++i) v[i] = values_int8[i] * channel_scale[i % channels];
  }
  return v;
}

void SparseMessage::validate(const std::string& where) const {
  if (rows == 0 || cols == 0 || channels == 0) throw Error(where, "empty message grid");
  if (!(cell_m > 0) || !std::isfinite(x_min_m) || !std::isfinite(y_min_m))
    throw Error(where, "bad grid geometry");
  if (!(ratio > 0 && ratio <= 1)) throw Error(where, "ratio outside (0, 1]");
  const std::uint32_t cells = static_cast<std::uint32_t>(rows) * cols;
  for (size_t i = 0; i < cell_indices.size(); ++i) {
    if (cell_indices[i] >= cells) throw Error(where, "cell index out of range");
    if (i > 0 && cell_indices[i] <= cell_indices[i - 1])
      throw Error(where, "cell indices not strictly increasing");
  }
  const size_t n = points() * channels;
  if (quant == WireQuant::kFp16) {
    if (values_fp16.size() != n) throw Error(where, "fp16 value count != points x channels");
    for (std::uint16_t h : values_fp16)
      if ((h & 0x7c00u) == 0x7c00u) throw Error(where, "non-finite fp16 value");
  } else {
    if (values_int8.size() != n) throw Error(where, "int8 value count != points x channels");
    if (channel_scale.size() != channels) throw Error(where, "int8 needs one scale per channel");
    for (float s : channel_scale)
      if (!std::isfinite(s) || s < 0) throw Error(where, "bad int8 channel scale");
  }
}

}  // namespace coopsim::core_model
