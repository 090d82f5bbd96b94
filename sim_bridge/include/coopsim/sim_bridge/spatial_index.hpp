#pragma once
// A uniform-grid spatial index over axis-aligned bounding boxes: the static world is
// a few thousand items spread over a few km^2, so a hash grid of ~20 m cells answers
// "everything within 80 m of this pose" by touching a few dozen cells.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim::sim_bridge {

struct Bbox {
  double xmin_m = 0, ymin_m = 0, xmax_m = 0, ymax_m = 0;
  static Bbox of(const std::vector<Vec2>& pts);
  double distance_to(Vec2 p) const;  // 0 inside
};

class SpatialIndex {
 public:
  explicit SpatialIndex(double cell_m = 20.0);

  // Adds an item (any integer id the caller chooses) with its bounding box. Throws
  // coopsim::Error for coordinates beyond +-1e8 m (no real net is that large; the
  // cell arithmetic would overflow). Boxes spanning more than kMaxCellsPerItem cells
  // are kept in a side list that every query checks, so one absurd lane shape cannot
  // make the index allocate millions of cells.
  void insert(int item, const Bbox& box);
  static constexpr long kMaxCellsPerItem = 4096;
  // Items whose bounding box comes within radius_m of centre, ascending, unique.
  std::vector<int> query(Vec2 centre, double radius_m) const;
  std::size_t size() const { return boxes_.size(); }
  double cell_m() const { return cell_m_; }

 private:
  std::int64_t key(int cx, int cy) const;
  double cell_m_;
  std::vector<Bbox> boxes_;  // by insertion order
  std::vector<int> items_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;  // -> insertion slots
  std::vector<int> large_;                                    // slots of oversized boxes
};

}  // namespace coopsim::sim_bridge
