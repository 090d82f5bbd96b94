// The nightly array script on a real Slurm: a private single-node cluster (Debian's
// slurm-wlm and munge, tests/slurm/single_node_slurm.sh) runs bench/slurm/nightly.sbatch
// as a 3-task array over a 3-cell matrix, then its merge step; the merged night equals
// the unsharded night of the same matrix (cells, config hashes, quality metrics exactly).
// Skipped, with the reason printed, where the cluster cannot start (not root, packages
// missing, daemons not coming up).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "bench_test_util.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs::testing {
namespace {

using test_support::TempDir;

// Starts the cluster in `dir`; stops it (and its jobs) when destroyed.
class SingleNodeSlurm {
 public:
  explicit SingleNodeSlurm(const std::string& dir)
      : dir_(dir), script_(test_support::source_dir() + "/tests/slurm/single_node_slurm.sh") {
    const auto r = shell(script_ + " start " + dir_);
    rc_ = r.first;
    output_ = r.second;
  }
  ~SingleNodeSlurm() { shell(script_ + " stop " + dir_); }
  bool started() const { return rc_ == 0; }
  int rc() const { return rc_; }
  const std::string& output() const { return output_; }
  std::string conf() const { return dir_ + "/slurm.conf"; }

  static std::pair<int, std::string> shell(const std::string& cmd) {
    std::string out;
    FILE* p = ::popen((cmd + " 2>&1").c_str(), "r");
    if (!p) return {-1, "popen failed"};
    char buf[4096];
    while (std::fgets(buf, sizeof(buf), p)) out += buf;
    const int st = ::pclose(p);
    return {WIFEXITED(st) ? WEXITSTATUS(st) : 128, out};
  }

 private:
  std::string dir_, script_, output_;
  int rc_ = -1;
};

TEST(SlurmArray, ThreeShardArrayMergedEqualsTheUnshardedNight) {
  TempDir t;
  SingleNodeSlurm slurm(t / "slurm");
  if (slurm.rc() == 77) GTEST_SKIP() << slurm.output();
  ASSERT_TRUE(slurm.started()) << slurm.output();

  const std::string matrix = write_matrix(t.str(), "slurm_nightly", 3, 15);
  const std::string sbatch_script = test_support::source_dir() + "/bench/slurm/nightly.sbatch";
  const std::string env = "SLURM_CONF=" + slurm.conf() +
                          " COOPSIM=" + test_support::coopsim_binary() + " MATRIX=" + matrix +
                          " BENCH_DIR=" + (t / "bd") + " JOBS=1";
  // The array: one shard per task, one CPU each (two tasks at a time on the 2-CPU node).
  const auto array = SingleNodeSlurm::shell(
      "cd " + t.str() + " && env " + env +
      " sbatch --parsable --wait --array=1-3 --cpus-per-task=1 --output=" + (t / "task-%a.out") +
      " " + sbatch_script);
  std::string tasks_log;
  for (int i = 1; i <= 3; ++i)
    tasks_log += test_support::read_bytes(t / ("task-" + std::to_string(i) + ".out"));
  ASSERT_EQ(array.first, 0) << array.second << tasks_log;
  const std::string array_id = array.second.substr(0, array.second.find_first_of(";\n"));
  const auto merge = SingleNodeSlurm::shell(
      "cd " + t.str() + " && env " + env + " ARRAY_JOB_ID=" + array_id +
      " sbatch --parsable --wait --output=" + (t / "merge.out") + " " + sbatch_script + " merge");
  ASSERT_EQ(merge.first, 0) << merge.second << test_support::read_bytes(t / "merge.out");

  const auto whole =
      bench(matrix + " --store " + (t / "all.sqlite") + " --out " + (t / "all") + " --jobs 2");
  ASSERT_EQ(whole.rc, 0) << whole.output;

  const auto merged = store_json(t / "bd/bench.sqlite");
  ASSERT_EQ(merged["nights"].size(), 1u) << merged.dump(1);
  EXPECT_EQ(merged["nights"][0]["shard"], "1,2,3/3");
  EXPECT_EQ(merged["nights"][0]["status"], "done");
  const auto all = store_json(t / "all.sqlite");
  EXPECT_EQ(merged["nights"][0]["matrix_hash"], all["nights"][0]["matrix_hash"]);
  const std::int64_t night = merged["nights"][0]["id"].get<std::int64_t>();
  const auto a = night_cells(all, all["nights"][0]["id"].get<std::int64_t>());
  const auto m = night_cells(merged, night);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(m.size(), a.size());
  for (const auto& [key, cell] : a) {
    ASSERT_EQ(m.count(key), 1u) << key;
    EXPECT_EQ(m.at(key)["config_hash"], cell["config_hash"]) << key;
    EXPECT_EQ(m.at(key)["status"], "done") << key;
    EXPECT_EQ(quality(m.at(key)), quality(cell)) << key;  // exactly
  }
  check_junit(t / ("bd/report/" + array_id + "/junit.xml"));
}

}  // namespace
}  // namespace coopsim::jobs::testing
