#include "coopsim/common/partners.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace coopsim {

std::vector<std::size_t> select_partners(const Pose& ego, const std::vector<Pose>& candidates,
                                         double range_m, int max_partners) {
  std::vector<std::pair<double, std::size_t>> in_range;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const double d = std::hypot(candidates[k].x_m - ego.x_m, candidates[k].y_m - ego.y_m);
    if (d <= range_m) in_range.push_back({d, k});
  }
  std::stable_sort(in_range.begin(), in_range.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::size_t> out;
  for (const auto& [d, k] : in_range) {
    if (static_cast<int>(out.size()) >= max_partners) break;
    out.push_back(k);
  }
  return out;
}

}  // namespace coopsim
