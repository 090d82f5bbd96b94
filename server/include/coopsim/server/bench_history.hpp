#pragma once
// Benchmark nights, read-only: the history `coopsim bench` keeps in the run store file,
// as trends over nights for the dashboard (`/bench`, `/api/bench/<matrix>`) and for the
// bench command's own report. The tables belong to the bench writer:
//
//   bench_nights(id, matrix, matrix_hash, git_commit, machine_fingerprint, machine_json,
//                shard, started_at, ended_at, status)        status running|done|partial|failed
//   bench_cells(id, night_id, cell_key, kind, config_hash, config_json, status, error,
//               metrics_json, out_dir, started_at, ended_at)  UNIQUE(night_id, cell_key)
//
// metrics_json is a flat object metric -> number; a key "X_reps" may hold the list of a
// metric's repetitions. A trend point is the cell's value in one night: the median of
// X_reps when that list is there (its min and max the spread), else X's number; so X and
// X_reps are one metric, X. Only cells with status "done" give points; nights of any
// status are listed. A store without the tables has no nights (has_tables() false):
// nothing here creates or writes them. Errors are coopsim::Error naming the file.
#include <cstdint>
#include <string>
#include <vector>

struct sqlite3;

namespace coopsim::server {

struct BenchNightInfo {
  std::int64_t id = 0;
  std::string matrix, matrix_hash, git_commit, machine_fingerprint, machine_json, shard;
  std::string started_at, ended_at, status;
  int cells_done = 0, cells_failed = 0, cells_other = 0;
};

struct BenchMatrixInfo {
  std::string matrix;
  std::int64_t nights = 0;
  std::vector<std::string> machine_fingerprints;  // newest night's first
  std::string last_started_at;
};

struct BenchPoint {
  std::int64_t night_id = 0;
  std::size_t night_index = 0;       // position in BenchTrend::nights
  double value = 0, lo = 0, hi = 0;  // lo/hi: the repetitions' range (value when none)
  int reps = 1;
};

struct BenchSeries {
  std::string cell_key, metric;
  std::vector<BenchPoint> points;  // night order
};

struct BenchTrend {
  std::string matrix, machine_fingerprint;
  std::vector<BenchNightInfo> nights;        // oldest first (started_at, then id)
  std::vector<BenchSeries> series;           // by metric, then cell_key
  std::vector<std::string> metrics() const;  // sorted, unique
};

class BenchHistory {
 public:
  // Opens the store read-only; Error when the file does not exist or is not SQLite.
  explicit BenchHistory(const std::string& store_path);
  ~BenchHistory();
  BenchHistory(const BenchHistory&) = delete;
  BenchHistory& operator=(const BenchHistory&) = delete;

  bool has_tables() const;                        // both bench tables exist
  std::vector<BenchMatrixInfo> matrices() const;  // by name; empty without the tables
  // The nights of `matrix` on machines with this fingerprint (empty: the fingerprint
  // of the matrix's newest night), and per (metric, cell_key) the series over them.
  // No nights (unknown matrix, no tables): an empty trend.
  BenchTrend trend(const std::string& matrix, const std::string& machine_fingerprint) const;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  sqlite3* db_ = nullptr;
};

// One trend plot (SVG document): `metric` over the trend's nights, one curve per cell,
// with the repetitions' range as whiskers; x ticks name each night ("#id MM-DD").
// Error when the trend has no point of the metric.
std::string render_bench_trend_svg(const BenchTrend& trend, const std::string& metric);

// For `coopsim bench` (or anyone): writes trend_<metric>.svg (characters outside
// [A-Za-z0-9._-] of the metric as '_') for every metric of `matrix`'s nights on
// `machine_fingerprint` (empty: the newest night's) into out_dir, created if needed;
// returns the paths, none when the store has no such nights. Errors name the store or
// the file that could not be written.
std::vector<std::string> write_bench_trend_plots(const std::string& store_path,
                                                 const std::string& matrix,
                                                 const std::string& machine_fingerprint,
                                                 const std::string& out_dir);

}  // namespace coopsim::server
