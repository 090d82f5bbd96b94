#include "coopsim/server/comm_stats.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coopsim/common/error.hpp"

namespace coopsim::server {

void StreamingStats::add(double value) {
  if (!std::isfinite(value)) throw Error("StreamingStats::add", "non-finite sample");
  if (!values_.empty() && value < values_.back()) sorted_ = false;
  values_.push_back(value);
  total_ += value;
}

void StreamingStats::sort() const {
  if (!sorted_) std::sort(values_.begin(), values_.end());
  sorted_ = true;
}

double StreamingStats::mean() const {
  return values_.empty() ? 0.0 : total_ / values_.size();
}

double StreamingStats::min() const {
  sort();
  return values_.empty() ? 0.0 : values_.front();
}

double StreamingStats::max() const {
  sort();
  return values_.empty() ? 0.0 : values_.back();
}

double StreamingStats::percentile(double p) const {
  if (!(p >= 0.0 && p <= 100.0)) {
    std::ostringstream msg;
    msg << "percentile " << p << " outside [0, 100]";
    throw Error("StreamingStats::percentile", msg.str());
  }
  if (values_.empty()) return 0.0;
  sort();
  const double rank = p / 100.0 * static_cast<double>(values_.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values_.size() - 1);
  const double frac = rank - static_cast<double>(lo);
  return values_[lo] + frac * (values_[hi] - values_[lo]);
}

StatsSummary StreamingStats::summary() const {
  StatsSummary s;
  s.count = count();
  s.total = total_;
  s.mean = mean();
  s.min = min();
  s.max = max();
  s.p50 = percentile(50);
  s.p95 = percentile(95);
  s.p99 = percentile(99);
  return s;
}

void ByteStats::add_message(const std::string& link, std::int64_t frame, std::uint64_t bytes) {
  const auto b = static_cast<double>(bytes);
  per_message_.add(b);
  links_[link].add(b);
  frame_totals_[frame] += b;
}

std::map<std::string, StatsSummary> ByteStats::per_link() const {
  std::map<std::string, StatsSummary> out;
  for (const auto& [link, stats] : links_) out[link] = stats.summary();
  return out;
}

StatsSummary ByteStats::per_frame() const {
  StreamingStats s;
  for (const auto& [frame, total] : frame_totals_) s.add(total);
  return s.summary();
}

}  // namespace coopsim::server
