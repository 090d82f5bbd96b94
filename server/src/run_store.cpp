#include "coopsim/server/run_store.hpp"

#include <sqlite3.h>

#include <limits>

#include "coopsim/common/build_info.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/utc_time.hpp"
#include "coopsim/server/machine_json.hpp"
#include "run_store_stmt.hpp"
#include "writer_identity.hpp"

namespace coopsim::server {

namespace {

const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS runs (
  id INTEGER PRIMARY KEY AUTOINCREMENT,
  scenario TEXT NOT NULL, method TEXT NOT NULL, config_json TEXT NOT NULL,
  git_commit TEXT NOT NULL, started_at TEXT NOT NULL, ended_at TEXT NOT NULL DEFAULT '',
  status TEXT NOT NULL, last_step INTEGER NOT NULL DEFAULT -1,
  totals_json TEXT NOT NULL DEFAULT '{}');
CREATE TABLE IF NOT EXISTS steps (
  run_id INTEGER NOT NULL REFERENCES runs(id), step INTEGER NOT NULL,
  sim_time_s REAL, rtf REAL, ap50 REAL, ap70 REAL,
  iou_vehicle REAL, iou_road REAL, iou_lane REAL, kb_per_message REAL, partners_mean REAL,
  messages INTEGER, bytes_out INTEGER, drops INTEGER, collisions INTEGER, hard_brakes INTEGER,
  min_ttc_s REAL, record_json TEXT NOT NULL,
  PRIMARY KEY (run_id, step));
CREATE TABLE IF NOT EXISTS buckets (
  run_id INTEGER NOT NULL REFERENCES runs(id), dimension TEXT NOT NULL, label TEXT NOT NULL,
  cav_steps INTEGER, ap50_defined INTEGER, ap70_defined INTEGER, ap50 REAL, ap70 REAL,
  num_gt INTEGER, iou_vehicle REAL, iou_road REAL, iou_lane REAL,
  bytes_per_message REAL, partners_mean REAL, messages INTEGER, drops INTEGER,
  PRIMARY KEY (run_id, dimension, label));
)sql";

const char* kRunColumns =
    "SELECT r.id, r.scenario, r.method, r.config_json, r.git_commit, r.started_at, r.ended_at, "
    "r.status, r.last_step, (SELECT COUNT(*) FROM steps s WHERE s.run_id = r.id), r.totals_json, "
    "r.machine_fingerprint, r.machine_json FROM runs r ";

RunInfo run_from(const Stmt& s) {
  RunInfo r;
  r.id = s.i64(0), r.scenario = s.text(1), r.method = s.text(2), r.config_json = s.text(3);
  r.git_commit = s.text(4), r.started_at = s.text(5), r.ended_at = s.text(6);
  r.status = s.text(7), r.last_step = s.i64(8), r.steps = s.i64(9), r.totals_json = s.text(10);
  r.machine_fingerprint = s.text(11), r.machine_json = s.text(12);
  return r;
}

}  // namespace

RunStore::RunStore(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw Error(path, "cannot open the run store: " + msg);
  }
  // Readers and one writer share the file; wait for a lock instead of failing at once.
  sqlite3_busy_timeout(db_, 10000);
  try {
    exec("PRAGMA journal_mode=WAL;");
    // NORMAL in WAL mode: a committed step survives a process kill (not a power cut).
    exec("PRAGMA synchronous=NORMAL;");
    exec("PRAGMA foreign_keys=ON;");
    exec(kSchema);
    add_columns();
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

RunStore::~RunStore() {
  sqlite3_close(db_);
}

void RunStore::exec(const char* sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errmsg(db_);
    sqlite3_free(err);
    throw Error(path_, "sqlite: " + msg);
  }
}

std::int64_t RunStore::create_run(const RunInfo& info) {
  const WriterIdentity w = this_process_writer();
  std::string fingerprint = info.machine_fingerprint, machine = info.machine_json;
  if (machine.empty()) {
    const nlohmann::json m = this_machine_json();
    machine = m.dump();
    fingerprint = m["fingerprint"].get<std::string>();
  }
  Stmt s(db_, path_,
         "INSERT INTO runs (scenario, method, config_json, git_commit, started_at, status, "
         "writer_pid, writer_host, writer_start, machine_fingerprint, machine_json) "
         "VALUES (?, ?, ?, ?, ?, 'running', ?, ?, ?, ?, ?)");
  s.bind(1, info.scenario).bind(2, info.method).bind(3, info.config_json);
  s.bind(4, info.git_commit.empty() ? build_commit() : info.git_commit).bind(5, utc_now_iso8601());
  s.bind(6, w.pid).bind(7, w.host).bind(8, w.start).bind(9, fingerprint).bind(10, machine);
  s.run();
  return sqlite3_last_insert_rowid(db_);
}

void RunStore::append_step(std::int64_t run_id, const StepRecord& record, const StepMetrics& m,
                           const std::vector<BucketMetrics>& touched,
                           const std::string& totals_json) {
  exec("BEGIN IMMEDIATE;");
  try {
    Stmt s(db_, path_,
           "INSERT INTO steps VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    s.bind(1, run_id).bind(2, m.step).bind(3, m.sim_time_s).bind(4, m.rtf).bind(5, m.ap50);
    s.bind(6, m.ap70).bind(7, m.iou_vehicle).bind(8, m.iou_road).bind(9, m.iou_lane);
    s.bind(10, m.kb_per_message).bind(11, m.partners_mean).bind(12, m.messages);
    s.bind(13, m.bytes_out).bind(14, m.drops).bind(15, m.collisions).bind(16, m.hard_brakes);
    s.bind(17, m.min_ttc_s).bind(18, step_record_to_json(record));
    s.run();
    upsert_buckets(run_id, touched);
    Stmt r(db_, path_, "UPDATE runs SET last_step = ?, totals_json = ? WHERE id = ?");
    r.bind(1, m.step).bind(2, totals_json).bind(3, run_id);
    r.run();
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

void RunStore::upsert_buckets(std::int64_t run_id, const std::vector<BucketMetrics>& rows) {
  Stmt b(db_, path_,
         "INSERT OR REPLACE INTO buckets VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const BucketMetrics& k : rows) {
    b.bind(1, run_id).bind(2, k.key.dimension).bind(3, k.key.label).bind(4, k.cav_steps);
    b.bind(5, int(k.ap50_defined)).bind(6, int(k.ap70_defined)).bind(7, k.ap50).bind(8, k.ap70);
    b.bind(9, static_cast<std::int64_t>(k.num_gt)).bind(10, k.iou_vehicle);
    b.bind(11, k.iou_road).bind(12, k.iou_lane).bind(13, k.bytes_per_message);
    b.bind(14, k.partners_mean).bind(15, k.messages).bind(16, k.drops);
    b.run();
    b.reset();
  }
}

void RunStore::write_buckets(std::int64_t run_id, const std::vector<BucketMetrics>& rows,
                             const std::string& totals_json) {
  exec("BEGIN IMMEDIATE;");
  try {
    upsert_buckets(run_id, rows);
    Stmt r(db_, path_, "UPDATE runs SET totals_json = ? WHERE id = ?");
    r.bind(1, totals_json).bind(2, run_id);
    r.run();
    exec("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

void RunStore::set_status(std::int64_t run_id, const std::string& status, bool ended) {
  Stmt s(db_, path_, "UPDATE runs SET status = ?, ended_at = ? WHERE id = ?");
  s.bind(1, status).bind(2, ended ? utc_now_iso8601() : std::string()).bind(3, run_id);
  s.run();
}

void RunStore::claim_run(std::int64_t run_id) {
  const WriterIdentity w = this_process_writer();
  Stmt s(db_, path_,
         "UPDATE runs SET status = 'running', ended_at = '', writer_pid = ?, writer_host = ?, "
         "writer_start = ? WHERE id = ?");
  s.bind(1, w.pid).bind(2, w.host).bind(3, w.start).bind(4, run_id);
  s.run();
}

std::vector<std::int64_t> RunStore::interrupt_orphaned_runs() {
  std::vector<std::pair<std::int64_t, WriterIdentity>> running;
  {
    Stmt s(db_, path_,
           "SELECT id, writer_pid, writer_host, writer_start FROM runs WHERE status = 'running'");
    while (s.step()) running.push_back({s.i64(0), {s.i64(1), s.text(2), s.text(3)}});
  }
  std::vector<std::int64_t> interrupted;
  for (const auto& [id, writer] : running) {
    if (!writer_is_gone(writer)) continue;
    // Only if nobody resumed it meanwhile (the writer columns would differ).
    Stmt u(db_, path_,
           "UPDATE runs SET status = 'interrupted', ended_at = ? WHERE id = ? AND "
           "status = 'running' AND writer_pid = ? AND writer_host = ? AND writer_start = ?");
    u.bind(1, utc_now_iso8601()).bind(2, id).bind(3, writer.pid).bind(4, writer.host);
    u.bind(5, writer.start);
    u.run();
    if (sqlite3_changes(db_) > 0) interrupted.push_back(id);
  }
  return interrupted;
}

std::vector<RunInfo> RunStore::runs() const {
  Stmt s(db_, path_, (std::string(kRunColumns) + "ORDER BY r.id DESC").c_str());
  std::vector<RunInfo> out;
  while (s.step()) out.push_back(run_from(s));
  return out;
}

std::optional<RunInfo> RunStore::run(std::int64_t run_id) const {
  Stmt s(db_, path_, (std::string(kRunColumns) + "WHERE r.id = ?").c_str());
  s.bind(1, run_id);
  if (!s.step()) return std::nullopt;
  return run_from(s);
}

std::vector<StepMetrics> RunStore::metrics(std::int64_t run_id, std::int64_t from,
                                           std::int64_t to) const {
  Stmt s(db_, path_,
         "SELECT step, sim_time_s, rtf, ap50, ap70, iou_vehicle, iou_road, iou_lane, "
         "kb_per_message, partners_mean, messages, bytes_out, drops, collisions, hard_brakes, "
         "min_ttc_s FROM steps WHERE run_id = ? AND step >= ? AND step <= ? ORDER BY step");
  s.bind(1, run_id).bind(2, from).bind(3, to);
  std::vector<StepMetrics> out;
  while (s.step()) {
    StepMetrics m;
    m.step = s.i64(0), m.sim_time_s = s.f64(1), m.rtf = s.f64(2), m.ap50 = s.f64(3);
    m.ap70 = s.f64(4), m.iou_vehicle = s.f64(5), m.iou_road = s.f64(6), m.iou_lane = s.f64(7);
    m.kb_per_message = s.f64(8), m.partners_mean = s.f64(9), m.messages = s.i64(10);
    m.bytes_out = s.i64(11), m.drops = s.i64(12), m.collisions = int(s.i64(13));
    m.hard_brakes = int(s.i64(14)), m.min_ttc_s = s.f64(15);
    out.push_back(m);
  }
  return out;
}

std::vector<BucketMetrics> RunStore::buckets(std::int64_t run_id) const {
  Stmt s(db_, path_,
         "SELECT dimension, label, cav_steps, ap50_defined, ap70_defined, ap50, ap70, num_gt, "
         "iou_vehicle, iou_road, iou_lane, bytes_per_message, partners_mean, messages, drops "
         "FROM buckets WHERE run_id = ? ORDER BY dimension, label");
  s.bind(1, run_id);
  std::vector<BucketMetrics> out;
  while (s.step()) {
    BucketMetrics b;
    b.key = {s.text(0), s.text(1)};
    b.cav_steps = s.i64(2), b.ap50_defined = s.i64(3) != 0, b.ap70_defined = s.i64(4) != 0;
    b.ap50 = s.f64(5), b.ap70 = s.f64(6), b.num_gt = s.i64(7), b.iou_vehicle = s.f64(8);
    b.iou_road = s.f64(9), b.iou_lane = s.f64(10), b.bytes_per_message = s.f64(11);
    b.partners_mean = s.f64(12), b.messages = s.i64(13), b.drops = s.i64(14);
    out.push_back(b);
  }
  return out;
}

std::vector<std::string> RunStore::step_records(std::int64_t run_id) const {
  Stmt s(db_, path_, "SELECT record_json FROM steps WHERE run_id = ? ORDER BY step");
  s.bind(1, run_id);
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.text(0));
  return out;
}

std::string RunStore::last_step_record(std::int64_t run_id) const {
  Stmt s(db_, path_, "SELECT record_json FROM steps WHERE run_id = ? ORDER BY step DESC LIMIT 1");
  s.bind(1, run_id);
  return s.step() ? s.text(0) : std::string();
}

}  // namespace coopsim::server
