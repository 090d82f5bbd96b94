#include "coopsim/server/live_scorer.hpp"

#include <algorithm>
#include <cmath>

#include "coopsim/common/error.hpp"
#include "coopsim/server/ap_accumulator.hpp"
#include "coopsim/server/comm_stats.hpp"
#include "coopsim/server/live_ap.hpp"
#include "live_scorer_png.hpp"

namespace coopsim::server {

namespace {

struct SegSums {
  std::array<std::uint64_t, 3> inter{}, uni{};
  void add(const SegCounts& c) {
    for (int k = 0; k < 3; ++k) inter[k] += c.intersection_px[k], uni[k] += c.union_px[k];
  }
  // Pooled IoU over frames, as SegIouAccumulator defines it; 0 when nothing arrived.
  double iou(int k) const { return uni[k] ? static_cast<double>(inter[k]) / uni[k] : 0.0; }
};

struct Bucket {
  IncrementalAp det{{0.5, 0.7}};
  SegSums seg;
  std::uint64_t cav_steps = 0, messages = 0, drops = 0, bytes = 0, partners = 0;
};

BucketMetrics row_of(const BucketKey& key, const Bucket& b) {
  BucketMetrics m;
  m.key = key;
  m.cav_steps = b.cav_steps;
  const ApResult a50 = b.det.ap(0.5), a70 = b.det.ap(0.7);
  m.ap50_defined = a50.defined, m.ap70_defined = a70.defined;
  m.ap50 = a50.value, m.ap70 = a70.value, m.num_gt = a50.num_gt;
  m.iou_vehicle = b.seg.iou(0), m.iou_road = b.seg.iou(1), m.iou_lane = b.seg.iou(2);
  m.messages = b.messages, m.drops = b.drops;
  m.bytes_per_message = b.messages ? static_cast<double>(b.bytes) / b.messages : 0.0;
  m.partners_mean = b.cav_steps ? static_cast<double>(b.partners) / b.cav_steps : 0.0;
  return m;
}

}  // namespace

struct LiveScorer::State {
  std::map<BucketKey, Bucket> buckets;
  int ap_every_steps = 1;
  std::uint64_t since_refresh = 0;
  std::vector<BucketKey> touched;        // since the last refresh
  std::vector<BucketMetrics> refreshed;  // rows computed at the last refresh
  StepMetrics last_scores;               // AP/IoU of the last refresh
  ByteStats bytes;
  std::map<std::string, StreamingStats> timings;
  std::map<std::string, std::uint64_t> drops;
  StreamingStats rtf, partners;
  RunTotals totals;
  std::int64_t last_step = -1;
  StepRecord latest;
};

LiveScorer::LiveScorer(int ap_every_steps) : s_(std::make_unique<State>()) {
  if (ap_every_steps < 1)
    throw Error("ap_every_steps", "must be >= 1, got " + std::to_string(ap_every_steps));
  s_->ap_every_steps = ap_every_steps;
}
LiveScorer::~LiveScorer() = default;
LiveScorer::LiveScorer(LiveScorer&&) noexcept = default;
LiveScorer& LiveScorer::operator=(LiveScorer&&) noexcept = default;

StepMetrics LiveScorer::ingest(const StepRecord& r) {
  return add(r, true);
}

void LiveScorer::replay(const StepRecord& r) {
  add(r, false);
}

void LiveScorer::refresh() {
  State& s = *s_;
  s.refreshed.clear();
  for (const BucketKey& k : s.touched) s.refreshed.push_back(row_of(k, s.buckets.at(k)));
  s.touched.clear();
  s.since_refresh = 0;
  const auto all = s.buckets.find(BucketKey{"all", "all"});
  if (all != s.buckets.end()) {
    const BucketMetrics row = row_of(all->first, all->second);
    StepMetrics& m = s.last_scores;
    m.ap50 = row.ap50, m.ap70 = row.ap70;
    m.iou_vehicle = row.iou_vehicle, m.iou_road = row.iou_road, m.iou_lane = row.iou_lane;
  }
}

StepMetrics LiveScorer::add(const StepRecord& r, bool score) {
  State& s = *s_;
  if (r.step <= s.last_step)
    throw Error("step " + std::to_string(r.step),
                "steps must increase (last scored step " + std::to_string(s.last_step) + ")");
  StepMetrics m;
  m.step = r.step;
  m.sim_time_s = r.sim_time_s;
  m.rtf = r.wall_time_s > 0 ? r.step_s / r.wall_time_s : 0.0;
  if (m.rtf > 0) s.rtf.add(m.rtf);
  if (score) s.refreshed.clear();
  std::uint64_t step_bytes = 0, partners = 0;
  for (const CavStep& c : r.cavs) {
    std::uint64_t cav_bytes = 0, cav_drops = 0;
    for (const WireMessage& msg : c.sent) {
      s.bytes.add_message(c.cav_id + "->" + msg.to, r.step, msg.bytes);
      cav_bytes += msg.bytes;
    }
    for (const auto& [reason, n] : c.drops) s.drops[reason] += n, cav_drops += n;
    for (const auto& [stage, ms] : c.timings_ms) s.timings[stage].add(ms);
    s.partners.add(c.condition.partners_heard);
    // Matched once per CAV-step; every bucket it lands in only appends the outcomes.
    const AreaMatch match = match_in_area(c.boxes, c.gt, EvalArea{}, {0.5, 0.7});
    for (const BucketKey& key : buckets_of(c.condition)) {
      Bucket& b = s.buckets[key];
      b.det.add(match);
      if (c.has_seg) b.seg.add(c.seg);
      b.cav_steps += 1;
      b.messages += c.sent.size(), b.bytes += cav_bytes, b.drops += cav_drops;
      b.partners += c.condition.partners_heard;
      if (std::find(s.touched.begin(), s.touched.end(), key) == s.touched.end())
        s.touched.push_back(key);
    }
    m.messages += c.sent.size();
    m.drops += cav_drops;
    step_bytes += cav_bytes;
    partners += c.condition.partners_heard;
  }
  m.bytes_out = step_bytes;
  m.kb_per_message = m.messages ? step_bytes / 1000.0 / m.messages : 0.0;
  m.partners_mean = r.cavs.empty() ? 0.0 : static_cast<double>(partners) / r.cavs.size();
  // AP rows every ap_every_steps-th step (never while replaying); rows in between carry
  // the last refresh's scores. A refresh merges the new predictions into each touched
  // bucket's sorted list and walks it once (live_ap.hpp).
  if (score && ++s.since_refresh >= static_cast<std::uint64_t>(s.ap_every_steps)) refresh();
  m.ap50 = s.last_scores.ap50, m.ap70 = s.last_scores.ap70;
  m.iou_vehicle = s.last_scores.iou_vehicle, m.iou_road = s.last_scores.iou_road;
  m.iou_lane = s.last_scores.iou_lane;
  m.collisions = r.safety.collisions;
  m.hard_brakes = r.safety.hard_brakes;
  m.min_ttc_s = std::isfinite(r.safety.min_ttc_s) ? r.safety.min_ttc_s : -1.0;

  RunTotals& t = s.totals;
  t.steps += 1, t.cav_steps += r.cavs.size();
  t.collisions += m.collisions, t.hard_brakes += m.hard_brakes;
  if (m.min_ttc_s >= 0 && (t.min_ttc_s < 0 || m.min_ttc_s < t.min_ttc_s)) t.min_ttc_s = m.min_ttc_s;
  s.last_step = r.step;
  s.latest = r;
  return m;
}

std::vector<BucketMetrics> LiveScorer::touched_buckets() const {
  return s_->refreshed;
}

std::vector<BucketMetrics> LiveScorer::buckets() const {
  std::vector<BucketMetrics> out;
  for (const auto& [k, b] : s_->buckets) out.push_back(row_of(k, b));
  return out;
}

RunTotals LiveScorer::totals() const {
  RunTotals t = s_->totals;
  const StatsSummary per_msg = s_->bytes.per_message();
  t.messages = per_msg.count;
  t.bytes_out = static_cast<std::uint64_t>(per_msg.total);
  t.bytes_per_message_mean = per_msg.mean;
  t.bytes_per_message_p95 = per_msg.p95;
  for (const auto& [link, sum] : s_->bytes.per_link()) t.bytes_per_link[link] = sum.total;
  t.drops = s_->drops;
  for (const auto& [stage, st] : s_->timings) t.timing_mean_ms[stage] = st.mean();
  t.partners_mean = s_->partners.mean();
  t.rtf_mean = s_->rtf.mean();
  return t;
}

std::int64_t LiveScorer::last_step() const {
  return s_->last_step;
}

std::string LiveScorer::latest_frame_png() const {
  if (s_->last_step < 0 || s_->latest.cavs.empty()) return {};
  return render_cav_png(s_->latest.cavs.front());
}

}  // namespace coopsim::server
