// The real `coopsim server --allow-writes` process, fed over HTTP POST, SIGKILLed while
// a client keeps posting steps; a restarted server resumes the run by id: every step
// that was acknowledged is stored, nothing is half-stored, and the run goes on with
// the same scores as an uninterrupted one.
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <thread>

#include "coopsim/server/live_scorer.hpp"
#include "coopsim/server/run_store.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"
#include "synthetic_run.hpp"

namespace coopsim::server {
namespace {

using nlohmann::json;

struct ServerProcess {
  pid_t pid = -1;
  int port = -1;
};

// Starts the server on a free port (AP refreshed every step, so rows are exact) and
// reads the port from its first stdout line.
ServerProcess start_server(const std::string& db) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    close(fds[0]);
    const std::string bin = std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim";
    execl(bin.c_str(), bin.c_str(), "server", "--http", "127.0.0.1:0", "--db", db.c_str(),
          "--allow-writes", "--ap-every", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  FILE* out = fdopen(fds[0], "r");
  char line[512] = {0};
  ServerProcess p{pid, -1};
  if (out && std::fgets(line, sizeof line, out))
    std::sscanf(line, "coopsim server: http://127.0.0.1:%d/", &p.port);
  if (out) std::fclose(out);
  return p;
}

TEST(ServerProcess, SigkillDuringPostsThenResumeByRunId) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  ServerProcess first = start_server(db);
  ASSERT_GT(first.port, 0) << "the server did not print its port";
  httplib::Client c1("127.0.0.1", first.port);
  auto created =
      c1.Post("/api/runs", R"({"scenario": "synthetic", "method": "core"})", "application/json");
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 201);
  const auto id = json::parse(created->body)["id"].get<std::int64_t>();
  const std::string steps_path = "/api/runs/" + std::to_string(id) + "/steps";

  // A client posts as fast as it can; the main thread kills the server mid-stream.
  std::atomic<std::int64_t> acked{-1};
  std::thread poster([&] {
    httplib::Client c("127.0.0.1", first.port);
    for (int k = 0; k < 100000; ++k) {
      auto res = c.Post(steps_path.c_str(), step_record_to_json(test::synthetic_step(k)),
                        "application/json");
      if (!res || res->status != 200) return;  // the server is gone
      acked = k;
    }
  });
  while (acked < 30) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(kill(first.pid, SIGKILL), 0);
  int status = 0;
  waitpid(first.pid, &status, 0);
  poster.join();
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);

  std::int64_t stored_last = -1;
  {
    RunStore store(db);
    const auto rows = store.metrics(id, 0, 1 << 30);
    ASSERT_GE(std::int64_t(rows.size()), acked + 1);  // every acknowledged step is there
    for (std::size_t i = 0; i < rows.size(); ++i) ASSERT_EQ(rows[i].step, std::int64_t(i));
    stored_last = rows.back().step;
    EXPECT_EQ(store.run(id)->last_step, stored_last);
  }

  ServerProcess second = start_server(db);
  ASSERT_GT(second.port, 0);
  httplib::Client c2("127.0.0.1", second.port);
  // Not live until resumed: a step is refused with 409.
  auto early =
      c2.Post(steps_path.c_str(), step_record_to_json(test::synthetic_step(stored_last + 1)),
              "application/json");
  ASSERT_TRUE(early);
  EXPECT_EQ(early->status, 409);
  auto resumed =
      c2.Post(("/api/runs/" + std::to_string(id) + "/resume").c_str(), "", "application/json");
  ASSERT_TRUE(resumed);
  ASSERT_EQ(resumed->status, 200);
  EXPECT_EQ(json::parse(resumed->body)["last_step"], stored_last);
  LiveScorer reference;
  StepMetrics expected;
  for (std::int64_t k = 0; k <= stored_last + 10; ++k) {
    expected = reference.ingest(test::synthetic_step(k));
    if (k <= stored_last) continue;
    auto res = c2.Post(steps_path.c_str(), step_record_to_json(test::synthetic_step(k)),
                       "application/json");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200) << res->body;
    if (k == stored_last + 10) {
      EXPECT_DOUBLE_EQ(json::parse(res->body)["ap50"].get<double>(), expected.ap50);
    }
  }
  auto summary = c2.Get(("/api/runs/" + std::to_string(id)).c_str());
  ASSERT_TRUE(summary);
  EXPECT_EQ(json::parse(summary->body)["steps"], stored_last + 11);
  kill(second.pid, SIGTERM);
  waitpid(second.pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "SIGTERM is a clean stop";
}

// Before: the second server started too (SO_REUSEPORT) and the kernel spread the POSTs
// over the two stores. Now it fails at once naming the address, exit code 1.
TEST(ServerProcess, SecondServerOnABusyPortFails) {
  test_support::TempDir dir;
  ServerProcess first = start_server(dir / "first.db");
  ASSERT_GT(first.port, 0) << "the server did not print its port";
  const std::string address = "127.0.0.1:" + std::to_string(first.port);
  const auto t0 = std::chrono::steady_clock::now();
  // `timeout`: before the fix the second server ran on (rc 124 here), never failing.
  const test_support::CliResult second = test_support::run_coopsim(
      "server --http " + address + " --db " + (dir / "second.db"), "timeout 10");
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(second.rc, 1) << second.output;
  EXPECT_NE(second.output.find("--http " + address + ": cannot bind"), std::string::npos)
      << second.output;
  EXPECT_LT(s, 5.0);
  kill(first.pid, SIGTERM);
  int status = 0;
  waitpid(first.pid, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

// A server SIGKILLed with a live run: the next server start marks it interrupted.
TEST(ServerProcess, RunOfAKilledServerIsInterruptedAtTheNextStart) {
  test_support::TempDir dir;
  const std::string db = dir / "runs.db";
  ServerProcess first = start_server(db);
  ASSERT_GT(first.port, 0);
  httplib::Client c1("127.0.0.1", first.port);
  auto created =
      c1.Post("/api/runs", R"({"scenario": "synthetic", "method": "core"})", "application/json");
  ASSERT_TRUE(created);
  const auto id = json::parse(created->body)["id"].get<std::int64_t>();
  kill(first.pid, SIGKILL);
  waitpid(first.pid, nullptr, 0);
  EXPECT_EQ(RunStore(db).run(id)->status, "running");
  ServerProcess second = start_server(db);
  ASSERT_GT(second.port, 0);
  httplib::Client c2("127.0.0.1", second.port);
  auto run = c2.Get(("/api/runs/" + std::to_string(id)).c_str());
  ASSERT_TRUE(run);
  EXPECT_EQ(json::parse(run->body)["status"], "interrupted");
  kill(second.pid, SIGTERM);
  waitpid(second.pid, nullptr, 0);
}

}  // namespace
}  // namespace coopsim::server
