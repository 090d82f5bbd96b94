#pragma once
// Private: counter-based randomness for the connectivity model. A draw is a pure
// function of (seed, sender, receiver, step, purpose), so results do not depend on the
// order in which links are evaluated or on which process evaluates them.
#include <cstdint>
#include <string>

namespace coopsim::comm::detail {

inline uint64_t splitmix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// FNV-1a: stable across platforms and runs (std::hash is not guaranteed to be).
inline uint64_t fnv1a(const std::string& s) {
  uint64_t h = 0xCBF29CE484222325ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001B3ull;
  }
  return h;
}

// Uniform in [0, 1) from the top 53 bits.
inline double link_uniform(uint64_t seed, const std::string& sender, const std::string& receiver,
                           int64_t step, uint64_t purpose) {
  uint64_t h = splitmix64(seed);
  h = splitmix64(h ^ fnv1a(sender));
  h = splitmix64(h ^ fnv1a(receiver));
  h = splitmix64(h ^ static_cast<uint64_t>(step));
  h = splitmix64(h ^ purpose);
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace coopsim::comm::detail
