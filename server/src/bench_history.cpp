#include "coopsim/server/bench_history.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "coopsim/common/error.hpp"
#include "run_store_stmt.hpp"

namespace coopsim::server {

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A cell's metrics as points: X_reps lists as their median (with range) under X.
std::map<std::string, BenchPoint> cell_points(const std::string& metrics_json) {
  const nlohmann::json m = nlohmann::json::parse(metrics_json, nullptr, false);
  std::map<std::string, BenchPoint> out;
  if (!m.is_object()) return out;
  for (const auto& [key, v] : m.items()) {
    if (!ends_with(key, "_reps") || !v.is_array()) continue;
    std::vector<double> reps;
    for (const auto& x : v)
      if (x.is_number()) reps.push_back(x.get<double>());
    if (reps.empty()) continue;
    BenchPoint p;
    p.value = median(reps);
    p.lo = *std::min_element(reps.begin(), reps.end());
    p.hi = *std::max_element(reps.begin(), reps.end());
    p.reps = static_cast<int>(reps.size());
    out[key.substr(0, key.size() - 5)] = p;
  }
  for (const auto& [key, v] : m.items()) {
    if (!v.is_number() || out.count(key)) continue;
    BenchPoint p;
    p.value = p.lo = p.hi = v.get<double>();
    out[key] = p;
  }
  return out;
}

const char* kNightCols =
    "id, matrix, matrix_hash, git_commit, machine_fingerprint, machine_json, shard, started_at, "
    "ended_at, status";

BenchNightInfo night_from(const Stmt& s) {
  BenchNightInfo n;
  n.id = s.i64(0), n.matrix = s.text(1), n.matrix_hash = s.text(2), n.git_commit = s.text(3);
  n.machine_fingerprint = s.text(4), n.machine_json = s.text(5), n.shard = s.text(6);
  n.started_at = s.text(7), n.ended_at = s.text(8), n.status = s.text(9);
  return n;
}

}  // namespace

std::vector<std::string> BenchTrend::metrics() const {
  std::set<std::string> m;
  for (const BenchSeries& s : series) m.insert(s.metric);
  return {m.begin(), m.end()};
}

BenchHistory::BenchHistory(const std::string& path) : path_(path) {
  // Read-only never creates a file; say so instead of SQLite's "unable to open".
  if (!std::filesystem::is_regular_file(path)) throw Error(path, "no run store here");
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw Error(path, "cannot open the run store: " + msg);
  }
  sqlite3_busy_timeout(db_, 10000);  // a night writing its cell: wait for the lock
}

BenchHistory::~BenchHistory() {
  sqlite3_close(db_);
}

bool BenchHistory::has_tables() const {
  Stmt s(db_, path_,
         "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND "
         "name IN ('bench_nights', 'bench_cells')");
  return s.step() && s.i64(0) == 2;
}

std::vector<BenchMatrixInfo> BenchHistory::matrices() const {
  std::vector<BenchMatrixInfo> out;
  if (!has_tables()) return out;
  Stmt s(db_, path_,
         "SELECT matrix, machine_fingerprint, COUNT(*), MAX(started_at) FROM bench_nights "
         "GROUP BY matrix, machine_fingerprint ORDER BY matrix, MAX(started_at) DESC, "
         "MAX(id) DESC");
  while (s.step()) {
    if (out.empty() || out.back().matrix != s.text(0)) {
      out.push_back({s.text(0), 0, {}, s.text(3)});
    }
    out.back().nights += s.i64(2);
    out.back().machine_fingerprints.push_back(s.text(1));
  }
  return out;
}

BenchTrend BenchHistory::trend(const std::string& matrix, const std::string& fingerprint) const {
  BenchTrend t;
  t.matrix = matrix;
  if (!has_tables()) return t;
  t.machine_fingerprint = fingerprint;
  if (fingerprint.empty()) {
    Stmt s(db_, path_,
           "SELECT machine_fingerprint FROM bench_nights WHERE matrix = ? "
           "ORDER BY started_at DESC, id DESC LIMIT 1");
    s.bind(1, matrix);
    if (!s.step()) return t;
    t.machine_fingerprint = s.text(0);
  }
  {
    Stmt s(db_, path_,
           (std::string("SELECT ") + kNightCols +
            " FROM bench_nights WHERE matrix = ? AND machine_fingerprint = ? "
            "ORDER BY started_at, id")
               .c_str());
    s.bind(1, matrix).bind(2, t.machine_fingerprint);
    while (s.step()) t.nights.push_back(night_from(s));
  }
  std::map<std::pair<std::string, std::string>, BenchSeries> series;  // (metric, cell)
  for (std::size_t i = 0; i < t.nights.size(); ++i) {
    BenchNightInfo& night = t.nights[i];
    Stmt c(db_, path_,
           "SELECT cell_key, status, metrics_json FROM bench_cells WHERE night_id = ? "
           "ORDER BY cell_key");
    c.bind(1, night.id);
    while (c.step()) {
      const std::string status = c.text(1);
      if (status != "done") {
        ++(status == "failed" ? night.cells_failed : night.cells_other);
        continue;
      }
      ++night.cells_done;
      for (auto& [metric, point] : cell_points(c.text(2))) {
        BenchSeries& s = series[{metric, c.text(0)}];
        s.metric = metric, s.cell_key = c.text(0);
        point.night_id = night.id, point.night_index = i;
        s.points.push_back(point);
      }
    }
  }
  for (auto& [key, s] : series) t.series.push_back(std::move(s));
  return t;
}

}  // namespace coopsim::server
