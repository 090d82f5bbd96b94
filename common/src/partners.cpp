#include "coopsim/common/partners.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "coopsim/common/error.hpp"

namespace coopsim {

void check_partner_rule(double range_m, int max_partners, const std::string& where) {
  if (!(range_m >= 0.0 && range_m <= PartnerRule::kMaxRangeM))
    throw Error(
        where + ": range_m",
        "must be in [0, " + std::to_string(static_cast<int>(PartnerRule::kMaxRangeM)) + "] m");
  if (max_partners < 0 || max_partners > PartnerRule::kMaxPartners)
    throw Error(where + ": max_partners",
                "must be in [0, " + std::to_string(PartnerRule::kMaxPartners) + "]");
}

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
