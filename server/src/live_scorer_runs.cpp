#include "coopsim/server/live_scorer_runs.hpp"

#include "coopsim/common/error.hpp"

namespace coopsim::server {

LiveRuns::LiveRuns(const std::string& db_path, int ap_every_steps)
    : db_path_(db_path), ap_every_steps_(ap_every_steps), store_(db_path) {
  LiveScorer check(ap_every_steps);  // rejects a bad value here, not at the first run
  // A writer starting is the moment to settle runs whose writer was killed: they would
  // otherwise stay "running" forever (and look live to every reader).
  store_.interrupt_orphaned_runs();
}

std::int64_t LiveRuns::start(const RunInfo& info) {
  std::lock_guard<std::mutex> lock(mu_);
  const std::int64_t id = store_.create_run(info);
  scorers_.emplace(id, LiveScorer{ap_every_steps_});
  return id;
}

std::int64_t LiveRuns::resume(std::int64_t run_id) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!store_.run(run_id))
    throw Error(db_path_, "no run with id " + std::to_string(run_id) + " to resume");
  LiveScorer scorer(ap_every_steps_);
  const std::vector<std::string> records = store_.step_records(run_id);
  for (std::size_t i = 0; i < records.size(); ++i)
    scorer.replay(step_record_from_json(records[i], db_path_ + ": run " + std::to_string(run_id) +
                                                        " stored step " + std::to_string(i)));
  scorer.refresh();  // one AP computation for the whole replayed run
  const std::int64_t last = scorer.last_step();
  scorers_[run_id] = std::move(scorer);
  store_.claim_run(run_id);  // this process is its writer now
  return last;
}

LiveScorer& LiveRuns::live(std::int64_t run_id) {
  const auto it = scorers_.find(run_id);
  if (it == scorers_.end())
    throw Error("run " + std::to_string(run_id), "not a live run (start or resume it first)");
  return it->second;
}

StepMetrics LiveRuns::ingest(std::int64_t run_id, const StepRecord& record) {
  std::lock_guard<std::mutex> lock(mu_);
  LiveScorer& scorer = live(run_id);
  const StepMetrics m = scorer.ingest(record);
  try {
    store_.append_step(run_id, record, m, scorer.touched_buckets(),
                       run_totals_to_json(scorer.totals()));
  } catch (...) {
    // The scorer is now a step ahead of the record: drop it, resume() rebuilds it.
    scorers_.erase(run_id);
    throw;
  }
  return m;
}

void LiveRuns::finish(std::int64_t run_id, const std::string& status) {
  std::lock_guard<std::mutex> lock(mu_);
  LiveScorer& scorer = live(run_id);
  // Rows may lag up to ap_every_steps - 1 steps: store the exact ones before closing.
  scorer.refresh();
  store_.write_buckets(run_id, scorer.touched_buckets(), run_totals_to_json(scorer.totals()));
  store_.set_status(run_id, status, true);
  scorers_.erase(run_id);
}

std::string LiveRuns::latest_frame_png(std::int64_t run_id) const {
  std::lock_guard<std::mutex> lock(mu_);
  const auto it = scorers_.find(run_id);
  return it == scorers_.end() ? std::string() : it->second.latest_frame_png();
}

bool LiveRuns::is_live(std::int64_t run_id) const {
  std::lock_guard<std::mutex> lock(mu_);
  return scorers_.count(run_id) != 0;
}

}  // namespace coopsim::server
