#pragma once
// Communication statistics: bytes per message, per link and per frame, and latency
// percentiles. StreamingStats keeps every sample (a run has at most a few hundred
// thousand messages, 8 bytes each) so percentiles are exact, not sketched.
// Percentiles interpolate linearly between order statistics (numpy's default), so
// p50 of {1, 2, 3, 4} is 2.5.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace coopsim::server {

struct StatsSummary {
  std::size_t count = 0;
  double mean = 0, min = 0, max = 0, total = 0;
  double p50 = 0, p95 = 0, p99 = 0;  // all 0 when count == 0 (never NaN)
};

class StreamingStats {
 public:
  void add(double value);  // non-finite values are a coopsim::Error
  std::size_t count() const { return values_.size(); }
  double total() const { return total_; }
  double mean() const;
  double min() const;
  double max() const;
  double percentile(double p) const;  // p in [0, 100]; 0 with no samples
  StatsSummary summary() const;

 private:
  void sort() const;
  mutable std::vector<double> values_;
  mutable bool sorted_ = true;
  double total_ = 0;
};

// Latency samples (one per delivered message, in ms by convention: name the series
// `latency_ms`) use the same class: p50/p95/p99 of StatsSummary.
using LatencyStats = StreamingStats;

// Bytes on the wire: one add() per message sent over `link` (e.g. "cav_1->cav_0")
// during `frame`.
class ByteStats {
 public:
  void add_message(const std::string& link, std::int64_t frame, std::uint64_t bytes);

  std::size_t messages() const { return per_message_.count(); }
  StatsSummary per_message() const { return per_message_.summary(); }
  // Each link's own per-message summary (its total = bytes over that link).
  std::map<std::string, StatsSummary> per_link() const;
  // Summary over frames of the bytes sent in each frame (all links together).
  StatsSummary per_frame() const;

 private:
  StreamingStats per_message_;
  std::map<std::string, StreamingStats> links_;
  std::map<std::int64_t, double> frame_totals_;
};

}  // namespace coopsim::server
