#pragma once
// Scores one run as its steps arrive: AP@0.5/0.7 and seg IoU overall and per
// connectivity bucket (bucket.hpp), bytes per message and per link, partners, drops by
// reason, per-stage timings and safety. Single-threaded: the owner serialises calls.
//
// Cost: each CAV-step is matched once (match_in_area) and its outcomes appended to the
// buckets it lands in (6); a refresh merges the new predictions into each touched
// bucket's sorted (score, TP) list and walks it once (live_ap.hpp), exact, no
// re-matching. bench_server_live (7 CAVs x 25 boxes per step, load ~7 on 2 cores, CPU
// time): an ingest with refresh ~18 ms after 1000 steps, ~44 ms after 3000 (0.67 s /
// 2.0 s when every refresh re-sorted all predictions). AP/IoU columns and bucket rows are
// refreshed every `ap_every_steps`-th ingest() (1: every step, `coopsim server
// --ap-every` default); rows in between carry the last refresh's values, and refresh()
// makes everything exact (finish, resume).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "coopsim/server/bucket.hpp"
#include "coopsim/server/step_record.hpp"

namespace coopsim::server {

// One row of "metrics over time": cumulative AP/IoU plus this step's rates.
struct StepMetrics {
  std::int64_t step = 0;
  double sim_time_s = 0;
  double rtf = 0;             // step_s / wall_time_s; 0 when wall time is unknown
  double ap50 = 0, ap70 = 0;  // cumulative up to this step (0 while undefined)
  double iou_vehicle = 0, iou_road = 0, iou_lane = 0;  // cumulative
  double kb_per_message = 0;                           // this step's mean (1 KB = 1000 bytes)
  double partners_mean = 0;                            // this step, over CAVs
  std::uint64_t messages = 0, bytes_out = 0, drops = 0;
  int collisions = 0, hard_brakes = 0;
  double min_ttc_s = -1;  // -1: no conflict this step
};

// One row of a per-condition table.
struct BucketMetrics {
  BucketKey key;
  std::uint64_t cav_steps = 0;
  bool ap50_defined = false, ap70_defined = false;
  double ap50 = 0, ap70 = 0;
  std::size_t num_gt = 0;
  double iou_vehicle = 0, iou_road = 0, iou_lane = 0;  // 0 when no seg counts arrived
  double bytes_per_message = 0, partners_mean = 0;
  std::uint64_t messages = 0, drops = 0;
};

struct RunTotals {
  std::uint64_t steps = 0, cav_steps = 0, messages = 0, bytes_out = 0;
  double bytes_per_message_mean = 0, bytes_per_message_p95 = 0;
  std::map<std::string, double> bytes_per_link;  // link -> total bytes
  std::map<std::string, std::uint64_t> drops;    // reason -> count
  std::map<std::string, double> timing_mean_ms;  // stage -> mean ms
  double partners_mean = 0, rtf_mean = 0;
  int collisions = 0, hard_brakes = 0;
  double min_ttc_s = -1;  // -1: none seen
};

class LiveScorer {
 public:
  explicit LiveScorer(int ap_every_steps = 1);  // Error when < 1
  ~LiveScorer();
  LiveScorer(LiveScorer&&) noexcept;
  LiveScorer& operator=(LiveScorer&&) noexcept;

  // Scores one step and returns its row. Steps must increase (Error otherwise: a
  // replayed or duplicated step would count twice).
  StepMetrics ingest(const StepRecord& r);
  // Accumulates a stored step without computing any AP (resume replays a whole run,
  // then calls refresh() once).
  void replay(const StepRecord& r);
  // Recomputes the rows of every bucket touched since the last refresh.
  void refresh();
  // The rows the last ingest()/refresh() recomputed (for the store's upsert); empty
  // when the last ingest() did not refresh.
  std::vector<BucketMetrics> touched_buckets() const;
  std::vector<BucketMetrics> buckets() const;
  RunTotals totals() const;
  std::int64_t last_step() const;  // -1 before the first step
  // The latest step's view of its first CAV: GT (green) vs predicted (red) boxes,
  // as PNG bytes; empty before the first step.
  std::string latest_frame_png() const;

 private:
  StepMetrics add(const StepRecord& r, bool score);
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace coopsim::server
