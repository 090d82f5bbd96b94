#pragma once
// Percentile bootstrap over time steps for `coopsim eval` (issue 16): 95% intervals of
// AP (overall and per partners bucket) and segmentation IoU without rerunning a method.
//
// Unit of resampling: the time step (dataset root, scenario, frame). Every CAV of a
// time step sees the same traffic, so its ego-frames are strongly correlated; they are
// drawn together (all ego-frames of a drawn time step enter the replicate, as many
// times as it was drawn). Resampling ego-frames one by one would give intervals that
// are too narrow.
//
// What is kept per ego-frame: its matched predictions (score and outcome per IoU
// threshold, after the area filter: AreaMatch), its visible GT count and the
// intersection / union pixels per segmentation class. A replicate is a weight per time
// step (how often it was drawn); AP is computed on the weighted pool exactly as
// DetectionAccumulator does on the unweighted one (a weight w repeats the frame w
// times), so all weights 1 give the point estimate.
//
// Interval: the 2.5th and 97.5th percentiles (linear interpolation) of the replicates
// where the value is defined (a bucket may have no GT in some replicate: those are
// counted in Interval::replicates_defined, not invented). Deterministic for a seed.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/seg_iou.hpp"

namespace coopsim::server {

struct TimeStepKey {
  std::string root, scenario;
  int frame = 0;
  bool operator<(const TimeStepKey& o) const {
    if (root != o.root) return root < o.root;
    if (scenario != o.scenario) return scenario < o.scenario;
    return frame < o.frame;
  }
};

struct SegPixels {
  std::uint64_t intersection_px = 0, union_px = 0;
};

struct Interval {
  bool defined = false;  // false when no replicate had the value defined
  double lo = 0.0, hi = 0.0;
  std::size_t replicates_defined = 0;
};

struct BootstrapResult {
  std::size_t replicates = 0, time_steps = 0;
  std::uint64_t seed = 0;
  std::vector<Interval> ap;                             // [threshold]
  std::map<std::string, std::vector<Interval>> bucket;  // [bucket][threshold]
  std::array<Interval, kNumSegClasses> seg{};           // kScoredSegClasses order
};

class TimeStepBootstrap {
 public:
  explicit TimeStepBootstrap(std::vector<double> thresholds);

  // One ego-frame of time step `key` in partners bucket `bucket`; seg only counts when
  // has_seg (the method returned masks and the dataset has them).
  void add_frame(const TimeStepKey& key, const std::string& bucket, AreaMatch match, bool has_seg,
                 const std::array<SegPixels, kNumSegClasses>& seg);

  std::size_t time_steps() const { return keys_.size(); }
  std::size_t frames() const { return frames_.size(); }

  // AP at threshold index t of the pool where time step k has weight weights[k]
  // (empty bucket = every frame). Undefined (false) when the pool has no visible GT.
  bool weighted_ap(std::size_t t, const std::vector<double>& weights, const std::string& bucket,
                   ApSorting sorting, double& ap) const;

  // N replicates (N >= 1) drawn with std::mt19937_64(seed).
  BootstrapResult run(std::size_t replicates, std::uint64_t seed, ApSorting sorting) const;

 private:
  struct Frame {
    std::size_t time_step;
    std::string bucket;
    AreaMatch match;
    bool has_seg;
    std::array<SegPixels, kNumSegClasses> seg;
  };
  struct Entry {  // one prediction in the global score order
    std::size_t frame, pred;
  };

  std::vector<double> thresholds_;
  std::map<TimeStepKey, std::size_t> keys_;
  std::vector<Frame> frames_;
  mutable std::vector<Entry> order_;  // sorted lazily, once, on first use
  mutable bool sorted_ = false;
  void sort_once() const;
};

// The interpolated percentile q in [0, 1] of values (sorted here).
double percentile(std::vector<double> values, double q);

}  // namespace coopsim::server
