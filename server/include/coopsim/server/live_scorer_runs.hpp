#pragma once
// The transport-free server core: live runs scored by LiveScorer and recorded in a
// RunStore as each step arrives. Thread-safe (one mutex): the DDS adapter, the HTTP
// POST endpoints and tests call it from any thread.
//
// Resume: resume(id) replays the run's stored StepRecords into a fresh LiveScorer, so a
// restarted server continues the same run id with exactly the accumulators it had.
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "coopsim/server/live_scorer.hpp"
#include "coopsim/server/run_store.hpp"

namespace coopsim::server {

class LiveRuns {
 public:
  // ap_every_steps: see LiveScorer (1 = AP refreshed every step).
  explicit LiveRuns(const std::string& db_path, int ap_every_steps = 1);

  std::int64_t start(const RunInfo& info);  // a new run, status "running"
  // Continues a stored run (status back to "running"); Error if the id is unknown.
  // Returns the last stored step (-1 when none), so the caller knows where to go on.
  std::int64_t resume(std::int64_t run_id);
  // Scores and stores one step (one transaction). Error for unknown/not-live runs and
  // for steps that do not increase.
  StepMetrics ingest(std::int64_t run_id, const StepRecord& record);
  void finish(std::int64_t run_id, const std::string& status = "done");

  // The latest BEV picture of a live run; empty when the run is not live or has no step.
  std::string latest_frame_png(std::int64_t run_id) const;
  bool is_live(std::int64_t run_id) const;
  const std::string& db_path() const { return db_path_; }

 private:
  LiveScorer& live(std::int64_t run_id);
  std::string db_path_;
  int ap_every_steps_ = 1;
  mutable std::mutex mu_;
  RunStore store_;
  std::map<std::int64_t, LiveScorer> scorers_;
};

// RunTotals as a JSON object text (stored in runs.totals_json).
std::string run_totals_to_json(const RunTotals& t);

}  // namespace coopsim::server
