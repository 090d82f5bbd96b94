#pragma once
// Counter-based randomness for the lidar: every ray's noise is a pure function of
// (sweep seed, ray index), so a sweep is identical whatever TBB's scheduling.
#include <cstdint>
#include <vector>

#include "coopsim/common/stable_hash.hpp"

namespace coopsim::raycast {

// SplitMix64 finaliser (common/stable_hash.hpp): a strong 64-bit mixer (passes
// BigCrush as a counter RNG).
using coopsim::mix64;

inline std::uint64_t ray_hash(std::uint64_t sweep_seed, std::uint64_t ray_index) {
  return mix64(sweep_seed + (ray_index + 1) * 0x9E3779B97F4A7C15ULL);
}

// Gaussian samples by table: entry i is sigma * Phi^-1((i + 0.5) / 2^12), so 12 hash
// bits give an N(0, sigma^2) draw (tails to 3.5 sigma, variance within 0.3%) with one
// load instead of a log, a sqrt and a cosine per point. 4096 floats stay in L1; a
// 2^16 table measured slower (L2 misses next to Embree's BVH traffic).
constexpr int kGaussBits = 12;
std::vector<float> gaussian_table(double sigma);

// exp(x) for x <= 0, within 1e-6 relative for x >= -10 (typical intensity decay times
// range) and 5e-6 down to -87: 2^(x log2 e) split into an exponent and a degree-6
// polynomial, inline (a libm call per point cost ~5% of a sweep).
inline float fast_exp_neg(float x) {
  x = x < -87.0f ? -87.0f : x;               // exp(-87) ~ 1.6e-38: the smallest normal float
  const float t = x * 1.44269504088896341f;  // log2(e)
  // i = round(t) (floor(t + 1/2) without a libm call on SSE2), so that the fraction
  // l = ln 2 * (t - i) lies in [-ln2/2, ln2/2) where a degree-6 Taylor series of
  // exp(l) is within 1.2e-7.
  const float u = t + 0.5f;
  int i = static_cast<int>(u);     // truncates towards zero ...
  i -= static_cast<float>(i) > u;  // ... so step down for negative fractions
  const float l = 0.693147180559945309f * (t - static_cast<float>(i));
  const float p =
      1.0f + l * (1.0f + l * (0.5f + l * (1.0f / 6 +
                                          l * (1.0f / 24 + l * (1.0f / 120 + l * (1.0f / 720))))));
  const std::uint32_t bits = static_cast<std::uint32_t>(i + 127) << 23;
  float scale;
  __builtin_memcpy(&scale, &bits, sizeof scale);
  return p * scale;
}

// Inverse standard normal CDF (Acklam's rational approximation, |rel err| < 1.2e-9).
double inverse_normal_cdf(double p);

}  // namespace coopsim::raycast
