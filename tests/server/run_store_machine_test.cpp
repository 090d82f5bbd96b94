// Every stored run names the commit and the machine that recorded it: in the store, in
// the HTTP JSON and on the dashboard's data; a store from before the machine columns
// gets them on open, and its old runs read as "not recorded".
#include <gtest/gtest.h>
#include <httplib.h>
#include <sqlite3.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "coopsim/common/build_info.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/server/live_scorer_runs.hpp"
#include "coopsim/server/machine_json.hpp"
#include "coopsim/server/run_store.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

using nlohmann::json;

const std::regex kCommit("^[0-9a-f]{40}(\\+dirty)?$");

TEST(RunStoreMachine, EveryStoredRunHasTheCommitAndTheMachine) {
  test_support::TempDir dir;
  LiveRuns runs(dir / "runs.db");
  RunInfo info;
  info.scenario = "town";
  info.method = "core";
  const auto id = runs.start(info);
  runs.ingest(id, test::synthetic_step(0));
  runs.finish(id);
  const RunInfo r = *RunStore(dir / "runs.db").run(id);
  EXPECT_TRUE(std::regex_match(r.git_commit, kCommit)) << r.git_commit;
  EXPECT_EQ(r.git_commit, build_commit());
  EXPECT_EQ(r.machine_fingerprint, machine_fingerprint());
  EXPECT_TRUE(std::regex_match(r.machine_fingerprint, std::regex("^[0-9a-f]{16}$")));
  const json m = json::parse(r.machine_json);
  const MachineInfo here = machine_info();
  EXPECT_EQ(m.at("cpu_model"), here.cpu_model);
  EXPECT_GT(m.at("cores").get<int>(), 0);
  EXPECT_GT(m.at("memory_bytes").get<std::uint64_t>(), 1ull << 28);
  EXPECT_EQ(m.at("hostname"), here.hostname);
  EXPECT_EQ(m.at("fingerprint"), r.machine_fingerprint);

  // A writer that names its commit keeps it.
  info.git_commit = std::string(40, 'a');
  const auto named = runs.start(info);
  EXPECT_EQ(RunStore(dir / "runs.db").run(named)->git_commit, std::string(40, 'a'));

  // The HTTP JSON carries both.
  HttpOptions o;
  o.port = 0;
  HttpServer http(runs, o);
  http.start_background();
  httplib::Client c("127.0.0.1", http.port());
  auto res = c.Get(("/api/runs/" + std::to_string(id)).c_str());
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  const json j = json::parse(res->body);
  EXPECT_EQ(j.at("git_commit"), build_commit());
  EXPECT_EQ(j.at("machine_fingerprint"), machine_fingerprint());
  EXPECT_EQ(j.at("machine").at("cpu_model"), here.cpu_model);
  auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_NE(page->body.find("id=\"run-build\""), std::string::npos);
  http.stop();
}

TEST(RunStoreMachine, AnOlderStoreGetsTheColumnsOnOpen) {
  test_support::TempDir dir;
  const std::string db = dir / "old.db";
  {
    // The runs table as the first stores had it, with one run in it.
    sqlite3* h = nullptr;
    ASSERT_EQ(sqlite3_open(db.c_str(), &h), SQLITE_OK);
    const char* sql =
        "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, scenario TEXT NOT NULL, "
        "method TEXT NOT NULL, config_json TEXT NOT NULL, git_commit TEXT NOT NULL, "
        "started_at TEXT NOT NULL, ended_at TEXT NOT NULL DEFAULT '', status TEXT NOT NULL, "
        "last_step INTEGER NOT NULL DEFAULT -1, totals_json TEXT NOT NULL DEFAULT '{}');"
        "INSERT INTO runs (scenario, method, config_json, git_commit, started_at, status) "
        "VALUES ('town', 'late', '{}', '', '2026-01-01T00:00:00Z', 'done');";
    ASSERT_EQ(sqlite3_exec(h, sql, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(h);
  }
  RunStore store(db);
  const RunInfo old = *store.run(1);
  EXPECT_EQ(old.method, "late");
  EXPECT_EQ(old.machine_json, "");
  EXPECT_EQ(machine_summary(old.machine_json), "");
  RunInfo info;
  info.scenario = "town";
  info.method = "core";
  const RunInfo fresh = *store.run(store.create_run(info));
  EXPECT_TRUE(std::regex_match(fresh.git_commit, kCommit));
  EXPECT_NE(machine_summary(fresh.machine_json).find(machine_info().cpu_model), std::string::npos);
  RunStore again(db);  // opening twice adds nothing twice
  EXPECT_EQ(again.runs().size(), 2u);
}

}  // namespace
}  // namespace coopsim::server
