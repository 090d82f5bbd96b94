// A night whose cell was killed for real (SIGKILL of the cell's child process while it
// runs): the cell is stored failed with its cause, the other cells go on, the night is
// partial and the command exits 1; running the same matrix again resumes that night
// and runs only the killed cell.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "bench_test_util.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs::testing {
namespace {

using test_support::TempDir;

// A child of `parent` whose command line contains `word` (0 when none yet).
pid_t child_with(pid_t parent, const std::string& word) {
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    char state = 0;
    int ppid = 0;
    if (std::sscanf(line.c_str() + close + 1, " %c %d", &state, &ppid) != 2 || ppid != parent)
      continue;
    std::string cmd = test_support::read_bytes((e.path() / "cmdline").string());
    for (char& c : cmd)
      if (c == '\0') c = ' ';
    if (cmd.find(word) != std::string::npos) return std::stoi(name);
  }
  return 0;
}

TEST(BenchResume, KilledCellIsTheOnlyOneRerun) {
  TempDir t;
  const std::string matrix = write_matrix(t.str(), "resume", 2, 25);
  const std::string args =
      matrix + " --store " + (t / "s.sqlite") + " --out " + (t / "out") + " --jobs 1 --no-progress";
  const pid_t bench_pid =
      test_support::spawn({test_support::coopsim_binary(), "bench", matrix, "--store",
                           t / "s.sqlite", "--out", t / "out", "--jobs", "1", "--no-progress"},
                          t / "first.log");
  // --jobs 1: the first cell in key order (run/.../core/...) runs alone; kill it mid-run.
  pid_t victim = 0;
  for (int i = 0; i < 600 && victim == 0; ++i) {
    victim = child_with(bench_pid, "/core/manifest/");
    if (victim == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_NE(victim, 0) << test_support::read_bytes(t / "first.log");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // well into the run
  ASSERT_EQ(::kill(victim, SIGKILL), 0);
  EXPECT_EQ(test_support::wait_code(bench_pid), 1) << test_support::read_bytes(t / "first.log");

  auto store = store_json(t / "s.sqlite");
  ASSERT_EQ(store["nights"].size(), 1u);
  EXPECT_EQ(store["nights"][0]["status"], "partial");
  auto cells = night_cells(store, 1);
  ASSERT_EQ(cells.size(), 2u);
  const std::string killed = "run/urban_grid/core/manifest/cavs3/seed42/steps25";
  const std::string other = "run/urban_grid/late/manifest/cavs3/seed42/steps25";
  EXPECT_EQ(cells.at(killed)["status"], "failed");
  EXPECT_NE(cells.at(killed)["error"].get<std::string>().find("killed by signal 9"),
            std::string::npos)
      << cells.at(killed)["error"];
  EXPECT_EQ(cells.at(other)["status"], "done") << cells.at(other)["error"];
  const auto junit = check_junit(t / "out/junit.xml");
  EXPECT_NE(junit.at("bench.resume." + killed + "/completed").find("error: killed by signal 9"),
            std::string::npos);
  const std::string other_summary = t / ("out/cells/" + other + "/rep0/summary.json");
  const auto other_mtime = std::filesystem::last_write_time(other_summary);
  const auto other_ended = cells.at(other)["ended_at"];

  const auto second = bench(args);
  ASSERT_EQ(second.rc, 0) << second.output;
  EXPECT_NE(second.output.find("resuming night 1 (1 cells finished)"), std::string::npos)
      << second.output;
  EXPECT_NE(second.output.find("2 cells (1 run, 1 skipped as finished, 0 failed)"),
            std::string::npos)
      << second.output;
  store = store_json(t / "s.sqlite");
  ASSERT_EQ(store["nights"].size(), 1u);  // the same night, now complete
  EXPECT_EQ(store["nights"][0]["status"], "done");
  cells = night_cells(store, 1);
  EXPECT_EQ(cells.at(killed)["status"], "done");
  EXPECT_EQ(cells.at(killed)["error"], "");
  EXPECT_GT(cells.at(killed)["metrics"]["ap50"].get<double>(), 0.0);
  // The finished cell was not run again: its row and its files are the first run's.
  EXPECT_EQ(std::filesystem::last_write_time(other_summary), other_mtime);
  EXPECT_EQ(cells.at(other)["ended_at"], other_ended);

  // --resume insists: with nothing left to resume it is an error.
  const auto third = bench(args + " --resume");
  EXPECT_EQ(third.rc, 1) << third.output;
  EXPECT_NE(third.output.find("no incomplete night"), std::string::npos) << third.output;
}

}  // namespace
}  // namespace coopsim::jobs::testing
