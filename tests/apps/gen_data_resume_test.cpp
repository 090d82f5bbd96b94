// A gen-data run killed with SIGKILL mid-run, then re-run, ends byte for byte equal to
// an uninterrupted run with the same seed (atomic frames + replay-and-skip resume); a
// re-run with another seed is refused and leaves the dataset as it was.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "coopsim/dataset/dataset_reader.hpp"
#include "gen_data_test_util.hpp"

namespace coopsim::cli::test {
namespace {

namespace fs = std::filesystem;

int count_yaml(const std::string& root) {
  int n = 0;
  if (!fs::exists(root)) return 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && e.path().extension() == ".yaml" && name != "data_protocol.yaml") ++n;
  }
  return n;
}

TEST(GenDataResume, KilledRunResumedEqualsUninterruptedRun) {
  const std::string args_tail = " --frames 12 --every 5 --seed 9";
  const auto whole = fresh_dir("resume_whole");
  auto r = run_coopsim("gen-data " + urban_grid() + " --out " + whole + args_tail);
  ASSERT_EQ(r.rc, 0) << r.output;
  const int total = count_yaml(whole);
  // Frames of more than one CAV (the convoy's five depart 1.5 s apart from t = 0).
  ASSERT_GT(total, 12 + 6);

  const auto killed = fresh_dir("resume_killed");
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string bin = coopsim_binary(), scen = urban_grid();
    freopen("/dev/null", "w", stderr);
    freopen("/dev/null", "w", stdout);
    execl(bin.c_str(), bin.c_str(), "gen-data", scen.c_str(), "--out", killed.c_str(), "--frames",
          "12", "--every", "5", "--seed", "9", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few frames are whole: mid-run, likely mid-frame.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (count_yaml(killed) < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  const int done_before = count_yaml(killed);
  ASSERT_LT(done_before, total) << "killed too late to test resume";
  EXPECT_FALSE(fs::exists(fs::path(killed) / "manifest.json"));

  r = run_coopsim("gen-data " + urban_grid() + " --out " + killed + args_tail);
  ASSERT_EQ(r.rc, 0) << r.output;
  // The resume cast only what was missing.
  EXPECT_NE(r.output.find("already complete"), std::string::npos);
  const auto a = tree_bytes(whole), b = tree_bytes(killed);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    const auto it = b.find(name);
    ASSERT_NE(it, b.end()) << name << " missing after resume";
    EXPECT_TRUE(it->second == bytes) << name << " differs after resume";
  }
  dataset::DatasetReader reader(killed);
  for (const auto& split : reader.splits()) {
    for (const auto cav : reader.cavs(split, "urban_grid")) {
      EXPECT_TRUE(reader.incomplete_frames(split, "urban_grid", cav).empty());
    }
  }
}

TEST(GenDataResume, OtherSeedIsRefusedAndLeavesTheDataset) {
  const auto root = fresh_dir("resume_other_seed");
  const std::string head = "gen-data " + urban_grid() + " --out " + root + " --every 5";
  auto r = run_coopsim(head + " --frames 1 --seed 8");
  ASSERT_EQ(r.rc, 0) << r.output;
  const auto before = tree_bytes(root);
  // Before: "1 already complete", the seed-8 clouds kept and manifest.json saying seed 7.
  r = run_coopsim(head + " --frames 1 --seed 7");
  EXPECT_EQ(r.rc, 1) << r.output;
  EXPECT_NE(r.output.find("coopsim: error: " + root), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("seed: 8 in manifest.json, now 7"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("seed: 8 in train/urban_grid/data_protocol.yaml, now 7"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(tree_bytes(root) == before) << "the refused run changed the dataset";
  // The same settings with more frames resume as before.
  r = run_coopsim(head + " --frames 2 --seed 8");
  ASSERT_EQ(r.rc, 0) << r.output;
  EXPECT_NE(r.output.find("already complete"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace coopsim::cli::test
