#include "coopsim/sim_bridge/cav_selection.hpp"

#include <algorithm>

namespace coopsim::sim_bridge {

double cav_hash_unit(const std::string& id, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a offset basis
  for (unsigned char c : id) {
    h ^= c;
    h *= 1099511628211ull;
  }
  // splitmix64 finaliser over the id hash mixed with the seed: FNV alone leaves
  // similar ids ("veh1", "veh2") too correlated in the high bits.
  std::uint64_t z = h ^ (seed + 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);  // 53 bits -> [0, 1)
}

bool CavSelector::on_departure(const std::string& id) {
  bool cav = false;
  switch (selection_.mode) {
    case CavMode::kIds:
      cav = std::find(selection_.ids.begin(), selection_.ids.end(), id) != selection_.ids.end();
      break;
    case CavMode::kRate:
      cav = cav_hash_unit(id, selection_.seed) < selection_.rate;
      break;
    case CavMode::kCount:
      cav = selected_ < selection_.count;
      break;
  }
  if (cav) ++selected_;
  return cav;
}

}  // namespace coopsim::sim_bridge
