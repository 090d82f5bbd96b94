#include "coopsim/core_model/message.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "coopsim/common/error.hpp"

namespace coopsim::core_model {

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
  if (!(ratio >= 0 && ratio <= 1)) throw Error(where, "ratio outside [0, 1]");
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
