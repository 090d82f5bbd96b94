#pragma once
// Detection AP for the live server, kept up to date one frame at a time.
//
// DetectionAccumulator (ap_accumulator.hpp) keeps every prediction and re-sorts all of
// them on each ap() call, which made a live refresh O(all predictions so far x log).
// Here each CAV-step is matched once when it arrives (match_in_area, the same matcher),
// and a bucket only keeps (score, true positive?) per counted prediction per threshold,
// in a list that stays sorted by descending score: a refresh stable-sorts the new
// entries, merges them in (std::merge is stable, so equal scores keep arrival order
// exactly as the global stable_sort does) and walks the list once for the VOC 2010
// all-point AP (divisions only at true positives). A result is cached until the next
// add(), so asking twice costs nothing. Results are bit-identical to DetectionAccumulator::ap(t,
// ApSorting::kGlobal) over the same frames in the same order (live_ap_test checks it),
// minus the curve, which the live tables do not show.
//
// Ignored predictions (only overlapping invisible GT) never enter the list; they are
// counted. Not thread-safe: ap() merges pending entries (the owner serialises calls).
#include <cstddef>
#include <vector>

#include "coopsim/server/ap_accumulator.hpp"

namespace coopsim::server {

class IncrementalAp {
 public:
  // Thresholds in the order of the AreaMatch outcomes given to add().
  explicit IncrementalAp(std::vector<double> thresholds = {0.5, 0.7});

  // O(predictions of the frame): appends the frame's counted predictions as pending.
  // `m` must be matched at this accumulator's thresholds (Error otherwise).
  void add(const AreaMatch& m);
  // Global-sorting AP at one of the thresholds (Error otherwise); `curve` stays empty.
  // O(new log new + all) per call: merges what arrived since the last call, one walk.
  ApResult ap(double iou_threshold) const;

  std::size_t frames() const { return frames_; }
  std::size_t num_gt() const { return num_gt_; }

 private:
  struct Entry {
    double score;
    bool tp;
  };
  struct List {
    std::vector<Entry> sorted, pending;
    std::size_t tp = 0, fp = 0, ignored = 0;
    bool cached = false;  // result is current (nothing added since)
    ApResult result;
  };
  std::size_t index_of(double iou_threshold) const;
  double walk(const std::vector<Entry>& sorted) const;

  std::vector<double> thresholds_;
  mutable std::vector<List> lists_;        // [threshold]; ap() merges pending into sorted
  mutable std::vector<Entry> merged_;      // scratch of the merge (capacity kept)
  mutable std::vector<double> precision_;  // scratch of walk()
  std::size_t frames_ = 0, num_gt_ = 0;
};

}  // namespace coopsim::server
