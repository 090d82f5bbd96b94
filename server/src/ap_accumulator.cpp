#include "coopsim/server/ap_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "coopsim/common/error.hpp"

namespace coopsim::server {

bool EvalArea::contains(double x_m, double y_m) const {
  if (radius_m > 0.0) return std::hypot(x_m, y_m) <= radius_m;
  return std::abs(x_m) <= half_x_m && std::abs(y_m) <= half_y_m;
}

std::vector<MatchOutcome> match_frame(const std::vector<BevBox>& preds,
                                      const std::vector<GtBox>& gts, double iou_threshold) {
  std::vector<std::size_t> order(preds.size());
  std::iota(order.begin(), order.end(), 0);
  // Stable: equal scores keep their input order, so results never depend on the sort.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return preds[a].score > preds[b].score; });
  std::vector<bool> taken(gts.size(), false);
  std::vector<MatchOutcome> out(preds.size(), MatchOutcome::kFalsePositive);
  for (const std::size_t p : order) {
    double best_iou = -1.0;
    std::size_t best = gts.size();
    bool hits_invisible = false;
    for (std::size_t g = 0; g < gts.size(); ++g) {
      const double iou = bev_iou(preds[p], gts[g].box);
      if (!gts[g].visible) {
        hits_invisible = hits_invisible || iou >= iou_threshold;
        continue;
      }
      if (!taken[g] && iou > best_iou) {
        best_iou = iou;
        best = g;
      }
    }
    if (best < gts.size() && best_iou >= iou_threshold) {
      taken[best] = true;
      out[p] = MatchOutcome::kTruePositive;
    } else if (hits_invisible) {
      out[p] = MatchOutcome::kIgnored;
    }
  }
  return out;
}

double voc_ap(const std::vector<double>& recall, const std::vector<double>& precision) {
  // Sentinels as in VOC 2010 / OpenCOOD: recall 0 -> 1, precision 0 at both ends, so the
  // recall never reached contributes nothing.
  std::vector<double> mrec{0.0}, mpre{0.0};
  mrec.insert(mrec.end(), recall.begin(), recall.end());
  mpre.insert(mpre.end(), precision.begin(), precision.end());
  mrec.push_back(1.0);
  mpre.push_back(0.0);
  for (std::size_t i = mpre.size() - 1; i-- > 0;) mpre[i] = std::max(mpre[i], mpre[i + 1]);
  double ap = 0.0;
  for (std::size_t i = 1; i < mrec.size(); ++i) {
    if (mrec[i] != mrec[i - 1]) ap += (mrec[i] - mrec[i - 1]) * mpre[i];
  }
  return ap;
}

DetectionAccumulator::DetectionAccumulator(EvalArea area, std::vector<double> thresholds)
    : area_(area), thresholds_(std::move(thresholds)), scored_(thresholds_.size()) {
  if (thresholds_.empty()) throw Error("DetectionAccumulator", "no IoU thresholds given");
  for (const double t : thresholds_) {
    if (!(t > 0.0 && t <= 1.0)) {
      std::ostringstream msg;
      msg << "IoU threshold " << t << " outside (0, 1]";
      throw Error("DetectionAccumulator", msg.str());
    }
  }
  if (area_.radius_m < 0.0 || area_.half_x_m < 0.0 || area_.half_y_m < 0.0)
    throw Error("DetectionAccumulator", "negative evaluation area");
}

AreaMatch match_in_area(const std::vector<BevBox>& preds, const std::vector<GtBox>& gts,
                        const EvalArea& area, const std::vector<double>& thresholds) {
  std::vector<BevBox> p;
  std::vector<GtBox> g;
  for (const auto& b : preds) {
    if (!std::isfinite(b.x_m) || !std::isfinite(b.y_m) || !std::isfinite(b.score))
      throw Error("DetectionAccumulator::add_frame", "prediction with a non-finite value");
    if (area.contains(b.x_m, b.y_m)) p.push_back(b);
  }
  AreaMatch m;
  for (const auto& b : gts) {
    if (!area.contains(b.box.x_m, b.box.y_m)) continue;
    g.push_back(b);
    (b.visible ? m.gt_visible : m.gt_invisible) += 1;
  }
  for (const auto& b : p) m.scores.push_back(b.score);
  for (const double t : thresholds) m.outcome.push_back(match_frame(p, g, t));
  return m;
}

FrameCounts DetectionAccumulator::add_frame(const std::vector<BevBox>& preds,
                                            const std::vector<GtBox>& gts) {
  return add_match(match_in_area(preds, gts, area_, thresholds_));
}

FrameCounts DetectionAccumulator::add_match(const AreaMatch& m) {
  if (m.outcome.size() != thresholds_.size())
    throw Error("DetectionAccumulator::add_match", "match has another number of thresholds");
  FrameCounts counts;
  counts.predictions = m.scores.size();
  counts.gt_visible = m.gt_visible;
  counts.gt_invisible = m.gt_invisible;
  for (std::size_t t = 0; t < thresholds_.size(); ++t) {
    std::size_t n[3] = {0, 0, 0};  // indexed by MatchOutcome
    for (std::size_t i = 0; i < m.scores.size(); ++i) {
      scored_[t].push_back({m.scores[i], frames_, m.outcome[t][i]});
      ++n[static_cast<int>(m.outcome[t][i])];
    }
    counts.tp.push_back(n[static_cast<int>(MatchOutcome::kTruePositive)]);
    counts.fp.push_back(n[static_cast<int>(MatchOutcome::kFalsePositive)]);
    counts.ignored.push_back(n[static_cast<int>(MatchOutcome::kIgnored)]);
  }
  gt_per_frame_.push_back(m.gt_visible);
  ++frames_;
  return counts;
}

std::size_t DetectionAccumulator::threshold_index(double iou_threshold) const {
  for (std::size_t t = 0; t < thresholds_.size(); ++t) {
    if (std::abs(thresholds_[t] - iou_threshold) < 1e-9) return t;
  }
  std::ostringstream msg;
  msg << "IoU threshold " << iou_threshold << " was not accumulated";
  throw Error("DetectionAccumulator::ap", msg.str());
}

DetectionAccumulator::OperatingPoint DetectionAccumulator::at_score(double iou_threshold,
                                                                    double min_score) const {
  OperatingPoint op;
  op.num_gt = std::accumulate(gt_per_frame_.begin(), gt_per_frame_.end(), std::size_t{0});
  for (const auto& s : scored_[threshold_index(iou_threshold)]) {
    if (s.score < min_score) continue;
    op.tp += s.outcome == MatchOutcome::kTruePositive;
    op.fp += s.outcome == MatchOutcome::kFalsePositive;
  }
  if (op.num_gt == 0) return op;
  op.defined = true;
  op.recall = static_cast<double>(op.tp) / static_cast<double>(op.num_gt);
  // No prediction at or above the threshold: precision 1 by the VOC convention would
  // flatter, 0 says nothing was found; 0 it is, with tp + fp = 0 in the JSON.
  op.precision =
      op.tp + op.fp == 0 ? 0.0 : static_cast<double>(op.tp) / static_cast<double>(op.tp + op.fp);
  return op;
}

ApResult DetectionAccumulator::ap(double iou_threshold, ApSorting sorting) const {
  const auto& all = scored_[threshold_index(iou_threshold)];
  ApResult r;
  r.num_gt = std::accumulate(gt_per_frame_.begin(), gt_per_frame_.end(), std::size_t{0});
  for (const auto& s : all) {
    r.num_tp += s.outcome == MatchOutcome::kTruePositive;
    r.num_fp += s.outcome == MatchOutcome::kFalsePositive;
    r.num_ignored += s.outcome == MatchOutcome::kIgnored;
  }
  if (r.num_gt == 0) {
    r.reason = "no visible ground truth in the evaluation area";
    return r;
  }
  r.defined = true;

  // Curve of one group of predictions: sort by score, cumulate TP/FP (ignored ones are
  // skipped entirely), then interpolate.
  auto curve_of = [](std::vector<Scored> group, std::size_t num_gt, std::vector<PrPoint>* curve) {
    std::stable_sort(group.begin(), group.end(),
                     [](const Scored& a, const Scored& b) { return a.score > b.score; });
    std::vector<double> rec, prec;
    std::size_t tp = 0, fp = 0;
    for (const auto& s : group) {
      if (s.outcome == MatchOutcome::kIgnored) continue;
      (s.outcome == MatchOutcome::kTruePositive ? tp : fp) += 1;
      rec.push_back(static_cast<double>(tp) / num_gt);
      prec.push_back(static_cast<double>(tp) / (tp + fp));
      if (curve) curve->push_back({rec.back(), prec.back(), s.score});
    }
    return voc_ap(rec, prec);
  };

  if (sorting == ApSorting::kGlobal) {
    r.value = curve_of(all, r.num_gt, &r.curve);
    r.frames_scored = frames_;
    return r;
  }
  // Per frame: group by frame (scored_ is appended frame by frame, so groups are runs).
  std::vector<std::vector<Scored>> by_frame(frames_);
  for (const auto& s : all) by_frame[s.frame].push_back(s);
  double sum = 0.0;
  for (std::size_t f = 0; f < frames_; ++f) {
    if (gt_per_frame_[f] == 0) continue;  // AP undefined in this frame: not averaged
    sum += curve_of(by_frame[f], gt_per_frame_[f], nullptr);
    ++r.frames_scored;
  }
  r.value = sum / r.frames_scored;
  return r;
}

}  // namespace coopsim::server
