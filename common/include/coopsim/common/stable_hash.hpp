#pragma once
// Hashes with a fixed definition, for seeds and draws that must not change between
// library versions or machines (std::hash may): FNV-1a over bytes, and the SplitMix64
// mixer. One copy for the CAV selection, the augmentation draws and the eval's noise.
#include <cstddef>
#include <cstdint>
#include <string>

namespace coopsim {

constexpr std::uint64_t kFnv1aOffset = 1469598103934665603ULL;

// FNV-1a of n bytes, continuing from h (kFnv1aOffset to start).
inline std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}
inline std::uint64_t fnv1a(const std::string& s) {
  return fnv1a(kFnv1aOffset, s.data(), s.size());
}

// The SplitMix64 finaliser (a 64-bit mixer) and the full step (golden-ratio increment).
inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
inline std::uint64_t splitmix64(std::uint64_t x) {
  return mix64(x + 0x9E3779B97F4A7C15ULL);
}

}  // namespace coopsim
