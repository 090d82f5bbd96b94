#include "coopsim/server/bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "coopsim/common/error.hpp"

namespace coopsim::server {

namespace {

// VOC AP of one weighted group of predictions in descending score order: a weight w
// counts the prediction w times (w is a whole number of draws), as if its frame had
// been copied w times into the pool. Ignored predictions are skipped, as in
// DetectionAccumulator::ap.
template <typename Visit>
double weighted_curve_ap(double num_gt, Visit&& visit, std::vector<double>& rec,
                         std::vector<double>& prec) {
  rec.clear();
  prec.clear();
  double tp = 0, fp = 0;
  visit([&](MatchOutcome o, double w) {
    if (o == MatchOutcome::kIgnored) return;
    for (int k = 0; k < static_cast<int>(w); ++k) {
      (o == MatchOutcome::kTruePositive ? tp : fp) += 1;
      rec.push_back(tp / num_gt);
      prec.push_back(tp / (tp + fp));
    }
  });
  return voc_ap(rec, prec);
}

}  // namespace

double percentile(std::vector<double> values, double q) {
  if (values.empty()) throw Error("percentile", "no values");
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

TimeStepBootstrap::TimeStepBootstrap(std::vector<double> thresholds)
    : thresholds_(std::move(thresholds)) {}

void TimeStepBootstrap::add_frame(const TimeStepKey& key, const std::string& bucket,
                                  AreaMatch match, bool has_seg,
                                  const std::array<SegPixels, kNumSegClasses>& seg) {
  if (match.outcome.size() != thresholds_.size())
    throw Error("TimeStepBootstrap::add_frame", "match has another number of thresholds");
  const std::size_t ts = keys_.emplace(key, keys_.size()).first->second;
  frames_.push_back({ts, bucket, std::move(match), has_seg, seg});
  sorted_ = false;
}

void TimeStepBootstrap::sort_once() const {
  if (sorted_) return;
  order_.clear();
  for (std::size_t f = 0; f < frames_.size(); ++f)
    for (std::size_t p = 0; p < frames_[f].match.scores.size(); ++p) order_.push_back({f, p});
  // Stable, frame by frame: the order DetectionAccumulator's global sort gives.
  std::stable_sort(order_.begin(), order_.end(), [&](const Entry& a, const Entry& b) {
    return frames_[a.frame].match.scores[a.pred] > frames_[b.frame].match.scores[b.pred];
  });
  sorted_ = true;
}

bool TimeStepBootstrap::weighted_ap(std::size_t t, const std::vector<double>& weights,
                                    const std::string& bucket, ApSorting sorting,
                                    double& ap) const {
  sort_once();
  auto in_pool = [&](const Frame& f) { return bucket.empty() || f.bucket == bucket; };
  std::vector<double> rec, prec;
  if (sorting == ApSorting::kPerFrame) {
    double sum = 0, n = 0;
    for (const Frame& f : frames_) {
      const double w = weights[f.time_step];
      if (w == 0 || !in_pool(f) || f.match.gt_visible == 0) continue;
      const auto visit = [&](auto&& add) {
        std::vector<std::size_t> idx(f.match.scores.size());
        for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
        std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) {
          return f.match.scores[a] > f.match.scores[b];
        });
        for (const std::size_t i : idx) add(f.match.outcome[t][i], 1.0);
      };
      sum += w * weighted_curve_ap(static_cast<double>(f.match.gt_visible), visit, rec, prec);
      n += w;
    }
    if (n == 0) return false;
    ap = sum / n;
    return true;
  }
  double num_gt = 0;
  for (const Frame& f : frames_)
    if (in_pool(f)) num_gt += weights[f.time_step] * static_cast<double>(f.match.gt_visible);
  if (num_gt == 0) return false;
  const auto visit = [&](auto&& add) {
    for (const Entry& e : order_) {
      const Frame& f = frames_[e.frame];
      const double w = weights[f.time_step];
      if (w != 0 && in_pool(f)) add(f.match.outcome[t][e.pred], w);
    }
  };
  ap = weighted_curve_ap(num_gt, visit, rec, prec);
  return true;
}

BootstrapResult TimeStepBootstrap::run(std::size_t replicates, std::uint64_t seed,
                                       ApSorting sorting) const {
  if (replicates == 0) throw Error("TimeStepBootstrap::run", "replicates must be >= 1");
  if (keys_.empty()) throw Error("TimeStepBootstrap::run", "no frames");
  const std::size_t nt = thresholds_.size(), n_steps = keys_.size();
  std::vector<std::string> buckets;
  for (const Frame& f : frames_)
    if (std::find(buckets.begin(), buckets.end(), f.bucket) == buckets.end())
      buckets.push_back(f.bucket);
  // samples[metric] = the defined replicate values; metrics: overall AP per threshold,
  // then per bucket and threshold, then seg classes.
  const std::size_t n_metrics = nt * (1 + buckets.size()) + kNumSegClasses;
  std::vector<std::vector<double>> samples(n_metrics);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> draw(0, n_steps - 1);
  std::vector<double> w(n_steps);
  for (std::size_t r = 0; r < replicates; ++r) {
    std::fill(w.begin(), w.end(), 0.0);
    for (std::size_t k = 0; k < n_steps; ++k) w[draw(rng)] += 1.0;
    double ap = 0;
    for (std::size_t t = 0; t < nt; ++t) {
      if (weighted_ap(t, w, "", sorting, ap)) samples[t].push_back(ap);
      for (std::size_t b = 0; b < buckets.size(); ++b)
        if (weighted_ap(t, w, buckets[b], sorting, ap)) samples[nt * (1 + b) + t].push_back(ap);
    }
    for (std::size_t c = 0; c < kNumSegClasses; ++c) {
      double inter = 0, uni = 0;
      for (const Frame& f : frames_) {
        if (!f.has_seg) continue;
        inter += w[f.time_step] * static_cast<double>(f.seg[c].intersection_px);
        uni += w[f.time_step] * static_cast<double>(f.seg[c].union_px);
      }
      if (uni > 0) samples[nt * (1 + buckets.size()) + c].push_back(inter / uni);
    }
  }
  auto interval = [&](const std::vector<double>& v) {
    Interval i;
    i.replicates_defined = v.size();
    if (v.empty()) return i;
    i.defined = true;
    i.lo = percentile(v, 0.025);
    i.hi = percentile(v, 0.975);
    return i;
  };
  BootstrapResult out;
  out.replicates = replicates;
  out.time_steps = n_steps;
  out.seed = seed;
  for (std::size_t t = 0; t < nt; ++t) out.ap.push_back(interval(samples[t]));
  for (std::size_t b = 0; b < buckets.size(); ++b)
    for (std::size_t t = 0; t < nt; ++t)
      out.bucket[buckets[b]].push_back(interval(samples[nt * (1 + b) + t]));
  for (std::size_t c = 0; c < kNumSegClasses; ++c)
    out.seg[c] = interval(samples[nt * (1 + buckets.size()) + c]);
  return out;
}

}  // namespace coopsim::server
