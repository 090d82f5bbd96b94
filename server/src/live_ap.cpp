#include "coopsim/server/live_ap.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "coopsim/common/error.hpp"

namespace coopsim::server {

IncrementalAp::IncrementalAp(std::vector<double> thresholds)
    : thresholds_(std::move(thresholds)), lists_(thresholds_.size()) {
  if (thresholds_.empty()) throw Error("IncrementalAp", "no IoU thresholds given");
}

void IncrementalAp::add(const AreaMatch& m) {
  if (m.outcome.size() != thresholds_.size())
    throw Error("IncrementalAp::add", "frame matched at " + std::to_string(m.outcome.size()) +
                                          " thresholds, expected " +
                                          std::to_string(thresholds_.size()));
  for (std::size_t t = 0; t < thresholds_.size(); ++t) {
    List& l = lists_[t];
    for (std::size_t i = 0; i < m.scores.size(); ++i) {
      switch (m.outcome[t][i]) {
        case MatchOutcome::kIgnored:
          ++l.ignored;
          break;
        case MatchOutcome::kTruePositive:
          ++l.tp;
          l.pending.push_back({m.scores[i], true});
          break;
        case MatchOutcome::kFalsePositive:
          ++l.fp;
          l.pending.push_back({m.scores[i], false});
          break;
      }
    }
  }
  for (List& l : lists_) l.cached = false;  // num_gt and frames changed
  num_gt_ += m.gt_visible;
  ++frames_;
}

std::size_t IncrementalAp::index_of(double iou_threshold) const {
  for (std::size_t t = 0; t < thresholds_.size(); ++t)
    if (std::abs(thresholds_[t] - iou_threshold) < 1e-9) return t;
  std::ostringstream msg;
  msg << "IoU threshold " << iou_threshold << " was not accumulated";
  throw Error("IncrementalAp::ap", msg.str());
}

ApResult IncrementalAp::ap(double iou_threshold) const {
  List& l = lists_[index_of(iou_threshold)];
  if (l.cached && l.pending.empty()) return l.result;
  const auto by_score = [](const Entry& a, const Entry& b) { return a.score > b.score; };
  if (!l.pending.empty()) {
    // std::merge is stable: of equal scores, the older entries (first range) come first.
    std::stable_sort(l.pending.begin(), l.pending.end(), by_score);
    // Into a scratch buffer with room to spare, so steady growth does not reallocate
    // (and page in) a fresh copy of the list on every refresh.
    const std::size_t need = l.sorted.size() + l.pending.size();
    merged_.clear();
    if (merged_.capacity() < need) merged_.reserve(need + need / 2);
    std::merge(l.sorted.begin(), l.sorted.end(), l.pending.begin(), l.pending.end(),
               std::back_inserter(merged_), by_score);
    l.sorted.swap(merged_);
    l.pending.clear();
  }
  ApResult r;
  r.num_gt = num_gt_;
  r.num_tp = l.tp, r.num_fp = l.fp, r.num_ignored = l.ignored;
  r.frames_scored = frames_;
  if (num_gt_ == 0) {
    r.reason = "no visible ground truth in the evaluation area";
  } else {
    r.defined = true;
    r.value = walk(l.sorted);
  }
  l.result = r;
  l.cached = true;
  return r;
}

// voc_ap() over the sorted list with the same arithmetic in the same order, so the value
// is bit-identical, but touching only the true positives: recall only changes there (the
// sum skips equal recalls), and the precision envelope at a TP is the max over later TPs
// (after a TP precision only falls until the next TP), so FPs only shift positions.
// The final step to recall 1 is weighted by the sentinel precision 0 and adds nothing.
double IncrementalAp::walk(const std::vector<Entry>& sorted) const {
  std::vector<double>& prec = precision_;  // [k-th TP]
  prec.clear();
  std::size_t tp = 0;
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    if (!sorted[i].tp) continue;
    ++tp;
    prec.push_back(static_cast<double>(tp) / (i + 1));  // tp / (tp + fp), as voc_ap gets it
  }
  double envelope = 0.0;
  for (std::size_t k = prec.size(); k-- > 0;) prec[k] = envelope = std::max(prec[k], envelope);
  double ap = 0.0, last_recall = 0.0;
  for (std::size_t k = 0; k < prec.size(); ++k) {
    const double recall = static_cast<double>(k + 1) / num_gt_;
    ap += (recall - last_recall) * prec[k];
    last_recall = recall;
  }
  return ap;
}

}  // namespace coopsim::server
