// A run whose writer died (SIGKILL) must not stay "running" forever: the next writer
// that opens the store (LiveRuns: a server or a run starting) marks it "interrupted".
// Runs of a live writer stay running, and stores made before writers were recorded get
// the new columns on open.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include "coopsim/server/live_scorer_runs.hpp"
#include "coopsim/server/run_store.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

// A child process starts a run, stores two steps, reports the id and waits to be killed.
std::pair<pid_t, std::int64_t> writer_child(const std::string& db) {
  int fds[2];
  if (pipe(fds) != 0) return {-1, 0};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    std::int64_t id = 0;
    try {
      LiveRuns runs(db);
      RunInfo info;
      info.scenario = "synthetic";
      info.method = "core";
      id = runs.start(info);
      runs.ingest(id, test::synthetic_step(0));
      runs.ingest(id, test::synthetic_step(1));
    } catch (...) {
      _exit(1);
    }
    if (write(fds[1], &id, sizeof id) != sizeof id) _exit(1);
    for (;;) pause();
  }
  close(fds[1]);
  std::int64_t id = 0;
  if (read(fds[0], &id, sizeof id) != sizeof id) id = 0;
  close(fds[0]);
  return {pid, id};
}

TEST(RunStoreOrphans, RunOfAKilledWriterIsInterruptedOnTheNextOpen) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  const auto [pid, id] = writer_child(db);
  ASSERT_GT(pid, 0);
  ASSERT_GT(id, 0) << "the child did not start its run";
  // This process's own run: its writer is alive.
  LiveRuns mine(db);
  RunInfo info;
  info.scenario = "synthetic";
  info.method = "late";
  const auto own = mine.start(info);
  // While the child lives, opening the store changes nothing.
  { LiveRuns again(db); }
  EXPECT_EQ(RunStore(db).run(id)->status, "running");

  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  EXPECT_EQ(RunStore(db).run(id)->status, "running") << "a read-only open changes nothing";
  {
    RunStore store(db);
    EXPECT_EQ(store.interrupt_orphaned_runs(), std::vector<std::int64_t>{id});
  }
  const auto run = RunStore(db).run(id);
  EXPECT_EQ(run->status, "interrupted");
  EXPECT_FALSE(run->ended_at.empty());
  EXPECT_EQ(run->steps, 2);  // its steps are kept: it can be resumed
  EXPECT_EQ(RunStore(db).run(own)->status, "running");

  // Resumed, the run belongs to this (live) process and stays running on the next open.
  LiveRuns resumer(db);
  EXPECT_EQ(resumer.resume(id), 1);
  { LiveRuns again(db); }
  EXPECT_EQ(RunStore(db).run(id)->status, "running");
}

TEST(RunStoreOrphans, KilledWriterIsSettledByTheNextLiveRuns) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  const auto [pid, id] = writer_child(db);
  ASSERT_GT(id, 0);
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  LiveRuns next(db);  // what `coopsim server` and a run open first
  EXPECT_EQ(RunStore(db).run(id)->status, "interrupted");
}

TEST(RunStoreOrphans, OldStoreGetsWriterColumnsAndKeepsItsRuns) {
  test_support::TempDir dir;
  const std::string db = dir / "old.db";
  sqlite3* raw = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &raw), SQLITE_OK);
  // The runs table as stores had it before writers were recorded.
  ASSERT_EQ(sqlite3_exec(raw,
                         "CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, "
                         "scenario TEXT NOT NULL, method TEXT NOT NULL, config_json TEXT NOT "
                         "NULL, git_commit TEXT NOT NULL, started_at TEXT NOT NULL, ended_at "
                         "TEXT NOT NULL DEFAULT '', status TEXT NOT NULL, last_step INTEGER NOT "
                         "NULL DEFAULT -1, totals_json TEXT NOT NULL DEFAULT '{}');"
                         "INSERT INTO runs (scenario, method, config_json, git_commit, "
                         "started_at, status) VALUES ('s', 'core', '{}', '', 'then', 'running');",
                         nullptr, nullptr, nullptr),
            SQLITE_OK);
  sqlite3_close(raw);
  {
    LiveRuns runs(db);  // migrates; the old run has no writer to check
    RunInfo info;
    info.scenario = "s";
    info.method = "core";
    runs.start(info);
  }
  RunStore store(db);
  const auto all = store.runs();
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].status, "running");  // unknown writer: left as it was
  EXPECT_EQ(all[0].status, "running");  // this process is alive
  { RunStore twice(db); }               // a second open does not migrate again
}

}  // namespace
}  // namespace coopsim::server
