#include "coopsim/sim_bridge/cav_selection.hpp"

#include <algorithm>

#include "coopsim/common/stable_hash.hpp"

namespace coopsim::sim_bridge {

double cav_hash_unit(const std::string& id, std::uint64_t seed) {
  // splitmix64 finaliser over the id's FNV-1a mixed with the seed: FNV alone leaves
  // similar ids ("veh1", "veh2") too correlated in the high bits.
  const std::uint64_t z = mix64(fnv1a(id) ^ (seed + 0x9e3779b97f4a7c15ull));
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
    case CavMode::kNearest:
      if (first_departed_.empty()) first_departed_ = id;
      break;
  }
  if (cav) ++selected_;
  return cav;
}

std::vector<std::string> CavSelector::pick_nearest(std::int64_t step,
                                                   const std::vector<std::string>& ids,
                                                   const std::vector<Vec2>& positions) {
  if (!picks_later() || step < selection_.at_step) return {};
  const std::string& anchor = selection_.anchor.empty() ? first_departed_ : selection_.anchor;
  const auto it = std::find(ids.begin(), ids.end(), anchor);
  if (it == ids.end()) return {};  // not on the road (yet, or any more): try next step
  const Vec2 a = positions[static_cast<std::size_t>(it - ids.begin())];
  std::vector<std::size_t> order(ids.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const auto d2 = [&](std::size_t i) {
    const double dx = positions[i].x - a.x, dy = positions[i].y - a.y;
    return dx * dx + dy * dy;
  };
  std::sort(order.begin(), order.end(), [&](std::size_t l, std::size_t r) {
    const double dl = d2(l), dr = d2(r);
    return dl != dr ? dl < dr : ids[l] < ids[r];
  });
  const std::size_t n =
      std::min<std::size_t>(order.size(), static_cast<std::size_t>(selection_.count));
  std::vector<std::string> picked;
  for (std::size_t k = 0; k < n; ++k) picked.push_back(ids[order[k]]);
  picked_ = true;
  selected_ = static_cast<int>(picked.size());
  return picked;
}

}  // namespace coopsim::sim_bridge
