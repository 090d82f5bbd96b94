// Benchmark nights read back as trends (bench_history.hpp), from a real SQLite store
// holding the bench writer's two tables (schema of issue 18), over real HTTP: the JSON
// route, the /bench page and write_bench_trend_plots; and a store without the tables.
#include <gtest/gtest.h>
#include <httplib.h>
#include <sqlite3.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/server/bench_history.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::server {
namespace {

using nlohmann::json;

void exec(sqlite3* h, const std::string& sql) {
  char* err = nullptr;
  ASSERT_EQ(sqlite3_exec(h, sql.c_str(), nullptr, nullptr, &err), SQLITE_OK) << err << sql;
}

const char *kMachineA = "00aa11bb22cc33dd", *kMachineB = "ffee000011112222";

// Three nights of "nightly" on machine A (the middle one partial: a cell failed), one
// on machine B, one night of "smoke"; the newest night is on A.
void write_nights(const std::string& db) {
  sqlite3* h = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
  exec(h,
       "CREATE TABLE bench_nights(id INTEGER PRIMARY KEY, matrix TEXT, matrix_hash TEXT, "
       "git_commit TEXT, machine_fingerprint TEXT, machine_json TEXT, shard TEXT, "
       "started_at TEXT, ended_at TEXT, status TEXT);"
       "CREATE TABLE bench_cells(id INTEGER PRIMARY KEY, night_id INTEGER, cell_key TEXT, "
       "kind TEXT, config_hash TEXT, config_json TEXT, status TEXT, error TEXT, "
       "metrics_json TEXT, out_dir TEXT, started_at TEXT, ended_at TEXT, "
       "UNIQUE(night_id, cell_key));");
  const std::string machine_a =
      R"({"cpu_model":"AMD EPYC","cores":2,"memory_bytes":8589934592,"hostname":"vm","fingerprint":"00aa11bb22cc33dd"})";
  auto night = [&](int id, const char* matrix, const char* fp, const char* day,
                   const char* status) {
    exec(h, "INSERT INTO bench_nights VALUES (" + std::to_string(id) + ", '" + matrix +
                "', 'h1', '" + std::string(40, char('a' + id)) + "', '" + fp + "', '" + machine_a +
                "', '', '2026-12-" + day + "T01:00:00Z', '2026-12-" + day + "T01:25:00Z', '" +
                status + "');");
  };
  auto cell = [&](int night_id, const char* key, const char* status, const std::string& m) {
    exec(h,
         "INSERT INTO bench_cells (night_id, cell_key, kind, config_hash, config_json, "
         "status, error, metrics_json, out_dir, started_at, ended_at) VALUES (" +
             std::to_string(night_id) + ", '" + key + "', 'run', 'c1', '{}', '" + status +
             "', '', '" + m + "', '/tmp/x', '', '');");
  };
  night(1, "nightly", kMachineA, "14", "done");
  night(2, "nightly", kMachineA, "15", "partial");
  night(3, "nightly", kMachineB, "15", "done");
  night(4, "nightly", kMachineA, "16", "done");
  night(5, "smoke", kMachineA, "16", "done");
  cell(1, "urban_grid/core/loss0", "done",
       R"({"ap50":0.91,"step_ms":140,"step_ms_reps":[150,130,140,170,120]})");
  cell(1, "urban_grid/late/loss0", "done", R"({"ap50":0.62,"step_ms":90})");
  cell(2, "urban_grid/core/loss0", "done",
       R"({"ap50":0.91,"step_ms":150,"step_ms_reps":[150,149,151,160,140]})");
  cell(2, "urban_grid/late/loss0", "failed", "{}");
  cell(3, "urban_grid/core/loss0", "done", R"({"ap50":0.5})");
  cell(4, "urban_grid/core/loss0", "done",
       R"({"ap50":0.90,"step_ms":131,"step_ms_reps":[131,129,135,128,133,131]})");
  cell(4, "urban_grid/late/loss0", "done", R"({"ap50":0.63,"step_ms":91})");
  cell(5, "smoke/core", "done", R"({"ap50":0.8})");
  sqlite3_close(h);
}

TEST(BenchHistory, TrendsOverNightsOfOneMachine) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  write_nights(db);
  const BenchHistory h(db);
  ASSERT_TRUE(h.has_tables());
  const auto m = h.matrices();
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].matrix, "nightly");
  EXPECT_EQ(m[0].nights, 4);
  EXPECT_EQ(m[0].machine_fingerprints, (std::vector<std::string>{kMachineA, kMachineB}));

  const BenchTrend t = h.trend("nightly", "");  // the newest night's machine: A
  EXPECT_EQ(t.machine_fingerprint, kMachineA);
  ASSERT_EQ(t.nights.size(), 3u);
  EXPECT_EQ(t.nights[1].id, 2);
  EXPECT_EQ(t.nights[1].status, "partial");
  EXPECT_EQ(t.nights[1].cells_done, 1);
  EXPECT_EQ(t.nights[1].cells_failed, 1);
  EXPECT_EQ(t.metrics(), (std::vector<std::string>{"ap50", "step_ms"}));  // no "_reps"
  const BenchSeries* core_ms = nullptr;
  const BenchSeries* late_ms = nullptr;
  for (const BenchSeries& s : t.series) {
    if (s.metric == "step_ms" && s.cell_key == "urban_grid/core/loss0") core_ms = &s;
    if (s.metric == "step_ms" && s.cell_key == "urban_grid/late/loss0") late_ms = &s;
  }
  ASSERT_TRUE(core_ms && late_ms);
  ASSERT_EQ(core_ms->points.size(), 3u);
  EXPECT_EQ(core_ms->points[0].value, 140);  // median of 150 130 140 170 120
  EXPECT_EQ(core_ms->points[0].lo, 120);
  EXPECT_EQ(core_ms->points[0].hi, 170);
  EXPECT_EQ(core_ms->points[0].reps, 5);
  EXPECT_EQ(core_ms->points[2].value, 131);  // even count: (131 + 131) / 2
  EXPECT_EQ(core_ms->points[2].night_index, 2u);
  ASSERT_EQ(late_ms->points.size(), 2u);  // the failed cell gives no point
  EXPECT_EQ(late_ms->points[1].night_id, 4);
  EXPECT_EQ(late_ms->points[1].reps, 1);

  EXPECT_EQ(h.trend("nightly", kMachineB).nights.size(), 1u);
  EXPECT_TRUE(h.trend("weekly", "").nights.empty());

  // The bench command's call: one SVG per metric, curves named by cell.
  const auto files = write_bench_trend_plots(db, "nightly", kMachineA, dir / "trends");
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(std::filesystem::path(files[1]).filename(), "trend_step_ms.svg");
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(files[1].c_str()));
  std::vector<std::string> texts;
  for (const auto& n : doc.select_nodes("//text")) texts.push_back(n.node().text().get());
  for (const char* want :
       {"urban_grid/core/loss0", "urban_grid/late/loss0", "#1 12-14", "#4 12-16", "step_ms"})
    EXPECT_NE(std::find(texts.begin(), texts.end(), want), texts.end()) << want;
  EXPECT_EQ(doc.select_nodes("//line[@class='whisker']").size(), 5u);
  // core's three nights are one curve; late, missing in night 2, is two lone points.
  EXPECT_EQ(doc.select_nodes("//polyline").size(), 1u);
  EXPECT_TRUE(write_bench_trend_plots(db, "weekly", "", dir / "none").empty());
  EXPECT_FALSE(std::filesystem::exists(dir / "none"));
  EXPECT_THROW(BenchHistory(dir / "missing.db"), Error);
}

class BenchRoutes : public ::testing::Test {
 protected:
  void serve(bool with_tables) {
    runs_ = std::make_unique<LiveRuns>(dir_ / "runs.db");
    if (with_tables) write_nights(dir_ / "runs.db");
    HttpOptions o;
    o.port = 0;
    server_ = std::make_unique<HttpServer>(*runs_, o);
    server_->start_background();
    client_ = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
  }
  std::pair<int, std::string> get(const std::string& path) {
    auto res = client_->Get(path.c_str());
    EXPECT_TRUE(res) << path;
    return res ? std::make_pair(res->status, res->body) : std::make_pair(-1, std::string());
  }
  test_support::TempDir dir_;
  std::unique_ptr<LiveRuns> runs_;
  std::unique_ptr<HttpServer> server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(BenchRoutes, JsonAndPageWithNights) {
  serve(true);
  auto [status, body] = get("/api/bench");
  ASSERT_EQ(status, 200);
  json j = json::parse(body);
  EXPECT_TRUE(j["benchmark_tables"].get<bool>());
  ASSERT_EQ(j["matrices"].size(), 2u);
  std::tie(status, body) = get("/api/bench/nightly");
  ASSERT_EQ(status, 200) << body;
  j = json::parse(body);
  EXPECT_EQ(j["machine_fingerprint"], kMachineA);
  EXPECT_EQ(j["nights"].size(), 3u);
  EXPECT_EQ(j["nights"][0]["machine"]["cpu_model"], "AMD EPYC");
  EXPECT_EQ(j["metrics"], json({"ap50", "step_ms"}));
  EXPECT_EQ(j["series"].size(), 4u);
  std::tie(status, body) = get(std::string("/api/bench/nightly?machine=") + kMachineB);
  ASSERT_EQ(status, 200);
  EXPECT_EQ(json::parse(body)["nights"].size(), 1u);
  EXPECT_EQ(get("/api/bench/weekly").first, 404);
  EXPECT_EQ(get("/api/bench/nightly?machine=NOT-HEX").first, 400);

  std::tie(status, body) = get("/bench");
  ASSERT_EQ(status, 200);
  EXPECT_NE(body.find("id=\"matrices\""), std::string::npos);
  EXPECT_NE(body.find("href=\"/bench?matrix=smoke\""), std::string::npos);
  std::tie(status, body) = get("/bench?matrix=nightly");
  ASSERT_EQ(status, 200);
  EXPECT_NE(body.find("id=\"nights\""), std::string::npos);
  EXPECT_NE(body.find("<figure class=\"trend\" data-metric=\"step_ms\">"), std::string::npos);
  EXPECT_NE(body.find("<figure class=\"trend\" data-metric=\"ap50\">"), std::string::npos);
  EXPECT_NE(body.find("urban_grid/late/loss0</text>"), std::string::npos);  // legend text
  std::tie(status, body) = get("/bench?matrix=weekly");
  EXPECT_NE(body.find("id=\"no-nights\""), std::string::npos);
  EXPECT_NE(get("/").second.find("href=\"/bench\""), std::string::npos);  // linked
}

TEST_F(BenchRoutes, StoreWithoutBenchTables) {
  serve(false);
  auto [status, body] = get("/api/bench");
  ASSERT_EQ(status, 200);
  const json j = json::parse(body);
  EXPECT_FALSE(j["benchmark_tables"].get<bool>());
  EXPECT_TRUE(j["matrices"].empty());
  std::tie(status, body) = get("/api/bench/nightly");
  EXPECT_EQ(status, 404);
  EXPECT_NE(body.find("no benchmark nights in this store"), std::string::npos) << body;
  std::tie(status, body) = get("/bench?matrix=nightly");
  ASSERT_EQ(status, 200);
  EXPECT_NE(body.find("id=\"no-bench\""), std::string::npos);
  EXPECT_NE(body.find("no benchmark nights"), std::string::npos);
  EXPECT_EQ(body.find("<figure"), std::string::npos);
}

}  // namespace
}  // namespace coopsim::server
