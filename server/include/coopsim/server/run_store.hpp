#pragma once
// The run store: one SQLite file (WAL mode) holding every run's record, so history is
// queryable across runs and nights.
//
//   runs     scenario, method, config JSON, git commit, start/end (UTC ISO 8601),
//            status (running, done, failed, interrupted), last step, run totals JSON,
//            the writer process (pid, host, start time) so a run whose writer died is
//            not `running` forever, and the machine (fingerprint + machine_json.hpp's
//            document); writer and machine columns are added to older stores on open
//   steps    one row per scored step (StepMetrics) plus the step's StepRecord JSON,
//            the replay log a restarted server resumes from
//   buckets  the per-condition table of each run, upserted as steps arrive
//
// append_step() is one transaction: a crash or SIGKILL loses at most the step in
// flight, never half a step. Each RunStore owns one connection (not thread-safe:
// one instance per thread; WAL lets readers in other connections/processes read while
// one writes). Errors are coopsim::Error naming the file and the SQL step.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/server/live_scorer.hpp"
#include "coopsim/server/step_record.hpp"

struct sqlite3;

namespace coopsim::server {

struct RunInfo {
  std::int64_t id = 0;
  std::string scenario, method, config_json = "{}", git_commit;
  std::string started_at, ended_at, status;
  std::int64_t last_step = -1, steps = 0;
  std::string totals_json = "{}";
  // The machine that recorded the run: machine_json.hpp's document and its fingerprint.
  // Empty only for runs stored before machines were recorded.
  std::string machine_fingerprint, machine_json;
};

class RunStore {
 public:
  explicit RunStore(const std::string& path);  // creates the file and schema if needed
  ~RunStore();
  RunStore(const RunStore&) = delete;
  RunStore& operator=(const RunStore&) = delete;

  // A new run with status "running"; scenario/method/config from `info`. Its commit is
  // info.git_commit or, when that is empty, this binary's (build_commit(): 40 hex digits,
  // "+dirty" when built from uncommitted changes); its machine is info's or, when
  // empty, this process's machine. So every stored run names both: for `coopsim run
  // --db` the run's own; for runs a server ingests (DDS, POST) the recording server's.
  std::int64_t create_run(const RunInfo& info);
  void append_step(std::int64_t run_id, const StepRecord& record, const StepMetrics& metrics,
                   const std::vector<BucketMetrics>& touched, const std::string& totals_json);
  // Bucket rows and totals alone (one transaction), e.g. the exact rows at finish.
  void write_buckets(std::int64_t run_id, const std::vector<BucketMetrics>& rows,
                     const std::string& totals_json);
  void set_status(std::int64_t run_id, const std::string& status, bool ended);
  // Status back to "running" with this process as the writer (resume).
  void claim_run(std::int64_t run_id);
  // Runs still "running" whose writer process is gone (killed, crashed: same host, pid
  // not alive with its start time) become "interrupted"; returns their ids. Writers on
  // other hosts and runs stored before writers were recorded are left as they are.
  std::vector<std::int64_t> interrupt_orphaned_runs();

  std::vector<RunInfo> runs() const;  // newest first
  std::optional<RunInfo> run(std::int64_t run_id) const;
  // Rows with from <= step <= to, ascending.
  std::vector<StepMetrics> metrics(std::int64_t run_id, std::int64_t from, std::int64_t to) const;
  std::vector<BucketMetrics> buckets(std::int64_t run_id) const;
  // The stored StepRecord JSON of every step, ascending (the replay log).
  std::vector<std::string> step_records(std::int64_t run_id) const;
  // The last stored StepRecord JSON; empty when the run has no step.
  std::string last_step_record(std::int64_t run_id) const;

  const std::string& path() const { return path_; }

 private:
  void exec(const char* sql) const;
  void add_columns();  // run_store_columns.cpp
  void upsert_buckets(std::int64_t run_id, const std::vector<BucketMetrics>& rows);
  std::string path_;
  sqlite3* db_ = nullptr;
};

}  // namespace coopsim::server
