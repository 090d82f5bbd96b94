// bench_nights and bench_cells in the SQLite run store file (next to server/'s runs
// table, which this file never touches). WAL, so the dashboard reads while a night
// writes; one transaction per cell; the schema is the dashboard's interface.

#include "bench_internal.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/utc_time.hpp"

#include <filesystem>

namespace coopsim::jobs::bench {

namespace {

constexpr const char* kSchema = R"(
CREATE TABLE IF NOT EXISTS bench_nights(id INTEGER PRIMARY KEY, matrix TEXT NOT NULL,
  matrix_hash TEXT NOT NULL, git_commit TEXT NOT NULL, machine_fingerprint TEXT NOT NULL,
  machine_json TEXT NOT NULL, shard TEXT NOT NULL DEFAULT '', started_at TEXT NOT NULL,
  ended_at TEXT NOT NULL DEFAULT '', status TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS bench_cells(id INTEGER PRIMARY KEY,
  night_id INTEGER NOT NULL REFERENCES bench_nights(id), cell_key TEXT NOT NULL,
  kind TEXT NOT NULL, config_hash TEXT NOT NULL, config_json TEXT NOT NULL,
  status TEXT NOT NULL, error TEXT NOT NULL DEFAULT '', metrics_json TEXT NOT NULL DEFAULT '{}',
  out_dir TEXT NOT NULL DEFAULT '', started_at TEXT, ended_at TEXT, UNIQUE(night_id, cell_key));
)";

constexpr const char* kNightCols =
    "id, matrix, matrix_hash, git_commit, machine_fingerprint, machine_json, shard, started_at, "
    "ended_at, status";

// One prepared statement, finalized when it goes.
class Stmt {
 public:
  Stmt(sqlite3* db, const std::string& sql, const std::string& where) : where_(where) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr) != SQLITE_OK)
      throw Error(where, std::string("SQL: ") + sqlite3_errmsg(db));
  }
  ~Stmt() { sqlite3_finalize(s_); }
  Stmt(const Stmt&) = delete;
  Stmt& operator=(const Stmt&) = delete;
  Stmt& bind(int i, const std::string& v) {
    sqlite3_bind_text(s_, i, v.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  Stmt& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(s_, i, v);
    return *this;
  }
  bool step() {
    const int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw Error(where_, std::string("SQL: ") + sqlite3_errmsg(sqlite3_db_handle(s_)));
  }
  std::string text(int i) const {
    const unsigned char* t = sqlite3_column_text(s_, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
  std::int64_t integer(int i) const { return sqlite3_column_int64(s_, i); }

 private:
  sqlite3_stmt* s_ = nullptr;
  std::string where_;
};

Night read_night(const Stmt& s) {
  Night n;
  n.id = s.integer(0);
  n.matrix = s.text(1);
  n.matrix_hash = s.text(2);
  n.git_commit = s.text(3);
  n.machine_fingerprint = s.text(4);
  n.machine_json = s.text(5);
  n.shard = s.text(6);
  n.started_at = s.text(7);
  n.ended_at = s.text(8);
  n.status = s.text(9);
  return n;
}

bool injected(const Night& n) {
  const auto j = nlohmann::json::parse(n.machine_json, nullptr, false);
  return j.is_object() && j.contains("test_injection");
}

}  // namespace

Store::Store(const std::string& path) : path_(path) {
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) create_output_dir(parent.string());
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "cannot open";
    sqlite3_close(db_);
    throw Error(path, "bench store: " + why);
  }
  sqlite3_busy_timeout(db_, 30000);  // shards of one machine may share the file
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA foreign_keys=ON");
  exec(kSchema);
}

Store::~Store() {
  sqlite3_close(db_);
}

void Store::exec(const std::string& sql) {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string why = err ? err : "unknown";
    sqlite3_free(err);
    throw Error(path_, "bench store: " + why);
  }
}

std::int64_t Store::add_night(const Night& n) {
  Stmt s(db_,
         "INSERT INTO bench_nights(matrix, matrix_hash, git_commit, machine_fingerprint, "
         "machine_json, shard, started_at, ended_at, status) VALUES(?,?,?,?,?,?,?,?,?)",
         path_);
  s.bind(1, n.matrix).bind(2, n.matrix_hash).bind(3, n.git_commit).bind(4, n.machine_fingerprint);
  s.bind(5, n.machine_json).bind(6, n.shard).bind(7, n.started_at).bind(8, n.ended_at);
  s.bind(9, n.status).step();
  return sqlite3_last_insert_rowid(db_);
}

void Store::end_night(std::int64_t id, const std::string& status, const std::string& ended_at) {
  Stmt s(db_, "UPDATE bench_nights SET status = ?, ended_at = ? WHERE id = ?", path_);
  s.bind(1, status).bind(2, ended_at).bind(3, id).step();
}

void Store::set_night_shard(std::int64_t id, const std::string& shard) {
  Stmt s(db_, "UPDATE bench_nights SET shard = ? WHERE id = ?", path_);
  s.bind(1, shard).bind(2, id).step();
}

void Store::set_night_fingerprint(std::int64_t id, const std::string& fingerprint) {
  Stmt s(db_, "UPDATE bench_nights SET machine_fingerprint = ? WHERE id = ?", path_);
  s.bind(1, fingerprint).bind(2, id).step();
}

std::optional<Night> Store::night(std::int64_t id) {
  Stmt s(db_, std::string("SELECT ") + kNightCols + " FROM bench_nights WHERE id = ?", path_);
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_night(s);
}

std::vector<Night> Store::nights() {
  Stmt s(db_, std::string("SELECT ") + kNightCols + " FROM bench_nights ORDER BY id", path_);
  std::vector<Night> out;
  while (s.step()) out.push_back(read_night(s));
  return out;
}

std::optional<Night> Store::resumable(const Night& like) {
  Stmt s(db_,
         std::string("SELECT ") + kNightCols +
             " FROM bench_nights WHERE matrix = ? AND matrix_hash = ? AND git_commit = ? AND "
             "machine_fingerprint = ? AND shard = ? AND machine_json = ? AND status != 'done' "
             "ORDER BY id DESC LIMIT 1",
         path_);
  s.bind(1, like.matrix).bind(2, like.matrix_hash).bind(3, like.git_commit);
  s.bind(4, like.machine_fingerprint).bind(5, like.shard).bind(6, like.machine_json);
  if (!s.step()) return std::nullopt;
  return read_night(s);
}

std::optional<Night> Store::baseline_for(const Night& current) {
  Stmt s(db_,
         std::string("SELECT ") + kNightCols +
             " FROM bench_nights WHERE matrix = ? AND machine_fingerprint = ? AND status = "
             "'done' AND id < ? ORDER BY id DESC",
         path_);
  s.bind(1, current.matrix).bind(2, current.machine_fingerprint).bind(3, current.id);
  while (s.step()) {
    Night n = read_night(s);
    if (!injected(n)) return n;
  }
  return std::nullopt;
}

std::vector<CellRow> Store::cells(std::int64_t night_id) {
  Stmt s(db_,
         "SELECT id, night_id, cell_key, kind, config_hash, config_json, status, error, "
         "metrics_json, out_dir, started_at, ended_at FROM bench_cells WHERE night_id = ? "
         "ORDER BY cell_key",
         path_);
  s.bind(1, night_id);
  std::vector<CellRow> out;
  while (s.step()) {
    CellRow c;
    c.id = s.integer(0);
    c.night_id = s.integer(1);
    c.cell_key = s.text(2);
    c.kind = s.text(3);
    c.config_hash = s.text(4);
    c.config_json = s.text(5);
    c.status = s.text(6);
    c.error = s.text(7);
    c.metrics = nlohmann::json::parse(s.text(8), nullptr, false);
    if (!c.metrics.is_object()) c.metrics = nlohmann::json::object();
    c.out_dir = s.text(9);
    c.started_at = s.text(10);
    c.ended_at = s.text(11);
    out.push_back(std::move(c));
  }
  return out;
}

void Store::put_cell(const CellRow& c) {
  exec("BEGIN IMMEDIATE");
  try {
    Stmt s(db_,
           "INSERT INTO bench_cells(night_id, cell_key, kind, config_hash, config_json, status, "
           "error, metrics_json, out_dir, started_at, ended_at) VALUES(?,?,?,?,?,?,?,?,?,?,?) "
           "ON CONFLICT(night_id, cell_key) DO UPDATE SET kind = excluded.kind, config_hash = "
           "excluded.config_hash, config_json = excluded.config_json, status = excluded.status, "
           "error = excluded.error, metrics_json = excluded.metrics_json, out_dir = "
           "excluded.out_dir, started_at = excluded.started_at, ended_at = excluded.ended_at",
           path_);
    s.bind(1, c.night_id).bind(2, c.cell_key).bind(3, c.kind).bind(4, c.config_hash);
    s.bind(5, c.config_json).bind(6, c.status).bind(7, c.error).bind(8, c.metrics.dump());
    s.bind(9, c.out_dir).bind(10, c.started_at).bind(11, c.ended_at).step();
  } catch (...) {
    exec("ROLLBACK");
    throw;
  }
  exec("COMMIT");
}

}  // namespace coopsim::jobs::bench
