#include "coopsim/common/half_float.hpp"

#include <cmath>
#include <cstring>

namespace coopsim {

using std::uint16_t;
using std::uint32_t;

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

}  // namespace coopsim
