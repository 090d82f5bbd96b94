#pragma once
// Counter-based randomness for the lidar: every ray's noise is a pure function of
// (sweep seed, ray index), so a sweep is identical whatever TBB's scheduling.
#include <cstdint>
#include <vector>

namespace coopsim::raycast {

// SplitMix64 finaliser: a strong 64-bit mixer (passes BigCrush as a counter RNG).
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

inline std::uint64_t ray_hash(std::uint64_t sweep_seed, std::uint64_t ray_index) {
  return mix64(sweep_seed + (ray_index + 1) * 0x9E3779B97F4A7C15ULL);
}

// Gaussian samples by table: entry i is sigma * Phi^-1((i + 0.5) / 2^16), so 16 hash
// bits give an N(0, sigma^2) draw (tails to 4.3 sigma, variance within 1e-3) with
// one load instead of a log, a sqrt and a cosine per point.
constexpr int kGaussBits = 16;
std::vector<float> gaussian_table(double sigma);

// Inverse standard normal CDF (Acklam's rational approximation, |rel err| < 1.2e-9).
double inverse_normal_cdf(double p);

}  // namespace coopsim::raycast
