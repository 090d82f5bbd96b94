#include "coopsim/sim_bridge/spatial_index.hpp"

#include <algorithm>
#include <cmath>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge {

Bbox Bbox::of(const std::vector<Vec2>& pts) {
  Bbox b;
  if (pts.empty()) return b;
  b.xmin_m = b.xmax_m = pts[0].x;
  b.ymin_m = b.ymax_m = pts[0].y;
  for (const Vec2& p : pts) {
    b.xmin_m = std::min(b.xmin_m, p.x);
    b.xmax_m = std::max(b.xmax_m, p.x);
    b.ymin_m = std::min(b.ymin_m, p.y);
    b.ymax_m = std::max(b.ymax_m, p.y);
  }
  return b;
}

double Bbox::distance_to(Vec2 p) const {
  const double dx = std::max({xmin_m - p.x, 0.0, p.x - xmax_m});
  const double dy = std::max({ymin_m - p.y, 0.0, p.y - ymax_m});
  return std::hypot(dx, dy);
}

SpatialIndex::SpatialIndex(double cell_m) : cell_m_(cell_m) {
  if (!(cell_m > 0.0)) throw Error("SpatialIndex", "cell_m must be > 0");
}

std::int64_t SpatialIndex::key(int cx, int cy) const {
  // Two 32-bit cell coordinates in one key (unsigned: shifting a negative is UB).
  const std::uint64_t k = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
                          static_cast<std::uint32_t>(cy);
  return static_cast<std::int64_t>(k);
}

void SpatialIndex::insert(int item, const Bbox& box) {
  constexpr double kLimitM = 1e8;
  for (double v : {box.xmin_m, box.ymin_m, box.xmax_m, box.ymax_m}) {
    if (!(std::fabs(v) <= kLimitM)) {
      throw Error("SpatialIndex", "coordinate " + std::to_string(v) +
                                      " m is beyond +-1e8 m (item " + std::to_string(item) + ")");
    }
  }
  const int slot = static_cast<int>(boxes_.size());
  boxes_.push_back(box);
  items_.push_back(item);
  const int cx0 = static_cast<int>(std::floor(box.xmin_m / cell_m_));
  const int cx1 = static_cast<int>(std::floor(box.xmax_m / cell_m_));
  const int cy0 = static_cast<int>(std::floor(box.ymin_m / cell_m_));
  const int cy1 = static_cast<int>(std::floor(box.ymax_m / cell_m_));
  if (static_cast<long>(cx1 - cx0 + 1) * (cy1 - cy0 + 1) > kMaxCellsPerItem) {
    large_.push_back(slot);
    return;
  }
  for (int cx = cx0; cx <= cx1; ++cx) {
    for (int cy = cy0; cy <= cy1; ++cy) cells_[key(cx, cy)].push_back(slot);
  }
}

std::vector<int> SpatialIndex::query(Vec2 c, double radius_m) const {
  if (!(std::fabs(c.x) <= 1e8 && std::fabs(c.y) <= 1e8 && radius_m >= 0.0 && radius_m <= 1e8)) {
    throw Error("SpatialIndex", "query centre beyond +-1e8 m or radius outside [0, 1e8] m");
  }
  // 0 = not looked at, 1 = hit, 2 = looked at and too far: an item listed in many
  // cells is tested once, and the hits come out in insertion order without a sort.
  std::vector<std::uint8_t> state(boxes_.size(), 0);
  auto test = [&](int s) {
    if (state[s] == 0) state[s] = boxes_[s].distance_to(c) <= radius_m ? 1 : 2;
  };
  for (int s : large_) test(s);
  const double span = 2.0 * radius_m / cell_m_ + 2.0;
  if (span * span > static_cast<double>(boxes_.size())) {
    // A query wider than the index has items: checking every box is cheaper.
    for (size_t s = 0; s < boxes_.size(); ++s) test(static_cast<int>(s));
  } else {
    const int cx0 = static_cast<int>(std::floor((c.x - radius_m) / cell_m_));
    const int cx1 = static_cast<int>(std::floor((c.x + radius_m) / cell_m_));
    const int cy0 = static_cast<int>(std::floor((c.y - radius_m) / cell_m_));
    const int cy1 = static_cast<int>(std::floor((c.y + radius_m) / cell_m_));
    for (int cx = cx0; cx <= cx1; ++cx) {
      for (int cy = cy0; cy <= cy1; ++cy) {
        const auto it = cells_.find(key(cx, cy));
        if (it == cells_.end()) continue;
        for (int s : it->second) test(s);
      }
    }
  }
  std::vector<int> out;
  bool sorted = true;
  for (size_t s = 0; s < state.size(); ++s) {
    if (state[s] != 1) continue;
    if (!out.empty() && items_[s] < out.back()) sorted = false;
    out.push_back(items_[s]);
  }
  if (!sorted) std::sort(out.begin(), out.end());
  return out;
}

}  // namespace coopsim::sim_bridge
