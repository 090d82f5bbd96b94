// The run store: every scored step survives a SIGKILL of the writing process, a
// restarted server resumes the same run id with the same accumulators, and readers in
// other connections see consistent prefixes while the writer writes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "coopsim/common/error.hpp"
#include "coopsim/server/live_scorer_runs.hpp"
#include "coopsim/server/run_store.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

RunInfo synthetic_info() {
  RunInfo info;
  info.scenario = "synthetic";
  info.method = "core";
  info.config_json = R"({"ratio": 0.81})";
  info.git_commit = "abc123";
  return info;
}

TEST(RunStore, StoresRunsStepsAndBuckets) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  LiveRuns runs(db);
  const std::int64_t id = runs.start(synthetic_info());
  LiveScorer reference;
  for (int k = 0; k < 10; ++k) {
    runs.ingest(id, test::synthetic_step(k));
    reference.ingest(test::synthetic_step(k));
  }
  runs.finish(id, "done");
  const std::int64_t other = runs.start(synthetic_info());

  RunStore store(db);
  const auto list = store.runs();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].id, other);  // newest first
  const RunInfo r = *store.run(id);
  EXPECT_EQ(r.status, "done");
  EXPECT_FALSE(r.ended_at.empty());
  EXPECT_EQ(r.steps, 10);
  EXPECT_EQ(r.last_step, 9);
  EXPECT_EQ(r.git_commit, "abc123");
  EXPECT_EQ(r.config_json, R"({"ratio": 0.81})");
  EXPECT_NE(r.totals_json.find("\"collisions\":1"), std::string::npos) << r.totals_json;
  EXPECT_FALSE(store.run(999));

  const auto rows = store.metrics(id, 2, 4);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].step, 2);
  EXPECT_EQ(rows[2].step, 4);
  EXPECT_EQ(store.metrics(id, 0, 100).back().min_ttc_s, -1.0);
  EXPECT_DOUBLE_EQ(store.metrics(id, 7, 7).at(0).min_ttc_s, 1.2);
  EXPECT_DOUBLE_EQ(store.metrics(id, 9, 9).at(0).ap50, 0.75);

  const auto stored = store.buckets(id);
  const auto live = reference.buckets();
  ASSERT_EQ(stored.size(), live.size());
  for (std::size_t i = 0; i < live.size(); ++i) {
    EXPECT_EQ(stored[i].key.dimension, live[i].key.dimension);
    EXPECT_EQ(stored[i].key.label, live[i].key.label);
    EXPECT_DOUBLE_EQ(stored[i].ap50, live[i].ap50) << live[i].key.label;
    EXPECT_EQ(stored[i].cav_steps, live[i].cav_steps);
    EXPECT_DOUBLE_EQ(stored[i].iou_lane, live[i].iou_lane);
  }
  EXPECT_TRUE(store.buckets(other).empty());
}

TEST(RunStore, FinishStoresExactBucketsWhenApIsRefreshedEveryNSteps) {
  test_support::TempDir dir;
  LiveRuns runs(dir / "runs.db", 4);
  const auto id = runs.start(synthetic_info());
  for (int k = 0; k < 10; ++k) runs.ingest(id, test::synthetic_step(k));
  RunStore store(dir / "runs.db");
  // Refreshed after steps 3 and 7: the stored "all" row is steps 0..7 (12 of 16).
  EXPECT_DOUBLE_EQ(store.buckets(id).front().ap50, 0.75);
  EXPECT_EQ(store.buckets(id).front().cav_steps, 8u);
  runs.finish(id);
  EXPECT_EQ(store.buckets(id).front().cav_steps, 10u);
  EXPECT_DOUBLE_EQ(store.buckets(id).front().ap50, 0.75);  // 15 of 20
  EXPECT_THROW(LiveRuns(dir / "runs.db", 0), Error);
}

TEST(RunStore, UnknownRunsAndDeadRunsAreErrors) {
  test_support::TempDir dir;
  LiveRuns runs(dir / "runs.db");
  EXPECT_THROW(runs.resume(42), Error);
  EXPECT_THROW(runs.ingest(42, test::synthetic_step(0)), Error);
  const auto id = runs.start(synthetic_info());
  runs.finish(id);
  EXPECT_THROW(runs.ingest(id, test::synthetic_step(0)), Error);  // finished: not live
  EXPECT_THROW(RunStore("/nonexistent_dir/x/runs.db"), Error);
}

// A child process scores steps slowly; the parent reads concurrently through its own
// connection, SIGKILLs the child mid-run, then resumes the run and goes on.
TEST(RunStore, SigkillLosesNoCommittedStepAndTheRunResumes) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  std::int64_t id = 0;
  {
    LiveRuns runs(db);
    id = runs.start(synthetic_info());
  }
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    try {
      LiveRuns runs(db);
      runs.resume(id);
      for (int k = 0; k < 100000; ++k) {
        runs.ingest(id, test::synthetic_step(k));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    } catch (...) {
      _exit(3);
    }
    _exit(0);
  }
  // Concurrent reader: every read sees steps 0..n-1 with nothing missing.
  RunStore reader(db);
  std::size_t seen = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (seen < 20 && std::chrono::steady_clock::now() < deadline) {
    const auto rows = reader.metrics(id, 0, 1000000);
    for (std::size_t i = 0; i < rows.size(); ++i) ASSERT_EQ(rows[i].step, std::int64_t(i));
    ASSERT_GE(rows.size(), seen);
    seen = rows.size();
  }
  ASSERT_GE(seen, 20u) << "the writer made no progress";
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child ended otherwise";

  const auto rows = reader.metrics(id, 0, 1000000);
  ASSERT_GE(rows.size(), seen);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows[i].step, std::int64_t(i));
  const std::int64_t n = static_cast<std::int64_t>(rows.size());
  EXPECT_EQ(reader.run(id)->last_step, n - 1);  // runs row committed with its step
  EXPECT_EQ(reader.run(id)->status, "running");

  // Restart: resume by id and continue for 10 more steps.
  LiveRuns runs(db);
  EXPECT_EQ(runs.resume(id), n - 1);
  EXPECT_THROW(runs.ingest(id, test::synthetic_step(n - 1)), Error);  // already stored
  LiveScorer reference;
  for (std::int64_t k = 0; k < n + 10; ++k) {
    if (k >= n) runs.ingest(id, test::synthetic_step(k));
    reference.ingest(test::synthetic_step(k));
  }
  runs.finish(id, "done");
  EXPECT_EQ(reader.run(id)->steps, n + 10);
  const auto stored = reader.buckets(id);
  const auto expected = reference.buckets();
  ASSERT_EQ(stored.size(), expected.size());
  for (std::size_t i = 0; i < stored.size(); ++i) {
    EXPECT_DOUBLE_EQ(stored[i].ap50, expected[i].ap50) << expected[i].key.label;
    EXPECT_EQ(stored[i].cav_steps, expected[i].cav_steps);
  }
  EXPECT_DOUBLE_EQ(reader.metrics(id, n + 9, n + 9).at(0).ap50, reference.buckets().front().ap50);
}

}  // namespace
}  // namespace coopsim::server
