#pragma once
// The parts of `coopsim bench` behind jobs/bench.hpp: the store, the child processes,
// the metric table and the comparison.
#include <sqlite3.h>
#include <sys/types.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coopsim/jobs/bench.hpp"
#include "coopsim/jobs/process_memory.hpp"

namespace coopsim::jobs::bench {

// ---- store (bench_store.cpp): bench_nights + bench_cells in the run store file ----

struct Night {
  std::int64_t id = 0;
  std::string matrix, matrix_hash, git_commit, machine_fingerprint, machine_json, shard;
  std::string started_at, ended_at, status;  // running | done | partial | failed
};

struct CellRow {
  std::int64_t id = 0, night_id = 0;
  std::string cell_key, kind, config_hash, config_json, status, error;
  nlohmann::json metrics = nlohmann::json::object();
  std::string out_dir, started_at, ended_at;
};

class Store {
 public:
  explicit Store(const std::string& path);  // creates the file and tables when absent
  ~Store();
  Store(const Store&) = delete;
  Store& operator=(const Store&) = delete;

  std::int64_t add_night(const Night& n);
  void end_night(std::int64_t id, const std::string& status, const std::string& ended_at);
  void set_night_shard(std::int64_t id, const std::string& shard);
  void set_night_fingerprint(std::int64_t id, const std::string& fingerprint);
  std::optional<Night> night(std::int64_t id);
  std::vector<Night> nights();
  // The newest night with these fields that is not done (running, partial, failed).
  std::optional<Night> resumable(const Night& like);
  // The newest done night before `current` with its matrix name and machine
  // fingerprint, not made under a test injection.
  std::optional<Night> baseline_for(const Night& current);
  std::vector<CellRow> cells(std::int64_t night_id);
  void put_cell(const CellRow& c);  // insert or replace (night_id, cell_key), one transaction
  const std::string& path() const { return path_; }

 private:
  void exec(const std::string& sql);
  sqlite3* db_ = nullptr;
  std::string path_;
};

// ---- process memory (bench_memory.cpp) ----

// The sampler and the metrics are public (coopsim/jobs/process_memory.hpp).
// The samples as CSV (t_s, rss_mb) and as an SVG plot with the warm-up level and the limit.
void write_memory_series(const std::vector<MemorySample>& samples, const std::string& csv_path,
                         const std::string& svg_path, const std::string& title, double warmup_frac,
                         double max_growth);

// ---- child processes (bench_child.cpp) ----

class Child {
 public:
  // fork + exec in its own process group, stdout/stderr to files, cwd `dir`.
  // `memory_sample_s` > 0: the process group's RSS every that many seconds, read while
  // polling (memory_samples()), and appended to `memory_csv_path` as each is taken, so
  // an hour's series survives a child that is killed, times out or takes `bench` down.
  void start(const std::vector<std::string>& argv, const std::string& dir,
             const std::string& stdout_path, const std::string& stderr_path, double timeout_s,
             double memory_sample_s = 0, const std::string& memory_csv_path = "");
  // True once the child has ended; `error` is empty on exit 0, else the cause.
  bool poll(std::string& error);
  void kill_group(int sig);
  bool running() const { return pid_ > 0; }
  // User + system CPU seconds of the ended child and the children it waited for
  // (wait4): on a machine others share, far steadier than its wall time.
  double cpu_s() const { return cpu_s_; }
  pid_t pid() const { return pid_; }
  const std::vector<MemorySample>& memory_samples() const { return memory_; }

 private:
  void sample_memory();
  pid_t pid_ = -1;
  std::string stderr_path_;
  double timeout_s_ = 0, cpu_s_ = 0, memory_sample_s_ = 0, next_sample_s_ = 0;
  std::vector<MemorySample> memory_;
  std::shared_ptr<std::FILE> memory_csv_;  // open while a sampled child runs
  bool timed_out_ = false;
  std::chrono::steady_clock::time_point started_, killed_at_;
};

std::string last_line(const std::string& path);  // the last non-empty line, "" if none

// ---- a cell (bench_cell_runner.cpp) ----

class CellJob {
 public:
  CellJob(const BenchCell& cell, const BenchMatrix& m, const std::string& cell_dir,
          const std::string& self_binary);
  void start();  // the first repetition
  bool poll();   // true when the cell is finished (all repetitions, or a failure)
  void stop(const std::string& why);  // kill the running child, record the cell failed
  CellRow row() const { return row_; }
  const BenchCell& cell() const { return cell_; }

 private:
  void start_rep();
  void finish_rep();
  const BenchCell cell_;
  const BenchMatrix& matrix_;
  std::string dir_, self_;
  int rep_ = 0, retries_ = 0;
  Child child_;
  std::vector<nlohmann::json> reps_;  // flat metrics of each repetition
  CellRow row_;
};

// Flat metrics of a run's summary.json.
nlohmann::json run_metrics(const nlohmann::json& summary);
// argv of a component repetition; empty with `why` when the program is missing.
std::vector<std::string> component_argv(const BenchCell& cell, const std::string& bin_dir,
                                        const std::string& self_binary, std::string& why);
// Flat metrics of a component's stdout; `why` names what was missing.
nlohmann::json component_metrics(const std::string& component, const std::string& out,
                                 std::string& why);
// Repetitions -> one flat object: the median under each name, the list under
// <name>_reps where they differ.
nlohmann::json combine_reps(const std::vector<nlohmann::json>& reps);

// ---- metrics and comparison (bench_metrics.cpp, bench_regression.cpp) ----

enum class MetricKind { quality, timing, info };
struct MetricInfo {
  MetricKind kind = MetricKind::info;
  bool higher_better = true;
};
MetricInfo metric_info(const std::string& name);
// The timing metrics a cell's regression check covers (config_json of the cell).
std::vector<std::string> checked_timings(const nlohmann::json& config);

// COOPSIM_BENCH_INJECT (test injection only): "slowdown:F" scales every timing by 1+F
// against its direction, "ap_drop:F" scales AP by 1-F; both: "slowdown:F,ap_drop:G".
// "" when unset.
std::string injection_text();
void apply_injection(const std::string& injection, nlohmann::json& metrics);

struct Check {
  std::string cell_key, metric, rule,
      verdict;  // verdict: ok | regression | improved | new | changed_config | failed
  double value = 0, baseline = 0;
  bool has_value = false, has_baseline = false;
  std::string message;
  bool failed() const { return verdict == "regression" || verdict == "failed"; }
};
std::vector<Check> compare_cells(const std::vector<CellRow>& cells,
                                 const std::vector<CellRow>& baseline, double tolerance);
double median(std::vector<double> v);

// ---- outputs (bench_report.cpp, bench_junit.cpp) ----

struct ReportInput {
  Night night;
  std::optional<Night> baseline;
  std::vector<CellRow> cells;
  std::vector<Check> checks;
  double tolerance = 0.1;
  std::string injection;
  double wall_s = 0;
};
void write_report_md(const ReportInput& in, const std::string& path);
void write_junit_xml(const ReportInput& in, const std::string& path);
nlohmann::json summary_json(const ReportInput& in);

}  // namespace coopsim::jobs::bench
