// Shards: 1/2 (from Kubernetes' JOB_COMPLETION_INDEX) and 2/2 (from Slurm's array
// variables), run at the same time into their own stores, then `coopsim bench merge`:
// the merged night has exactly the unsharded night's cells, config hashes and quality
// metrics (a run repeats bit for bit for a seed, whatever runs beside it).
#include <gtest/gtest.h>

#include "bench_test_util.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs::testing {
namespace {

using test_support::TempDir;

TEST(BenchShard, ShardsMergedEqualUnsharded) {
  TempDir t;
  const std::string matrix = write_matrix(t.str(), "sharded", 2, 25);
  const std::string bin = test_support::coopsim_binary();
  // The two shards and the unsharded night side by side, one cell each at a time.
  const pid_t s1 =
      test_support::spawn({"env", "JOB_COMPLETION_INDEX=0", bin, "bench", matrix, "--shards", "2",
                           "--store", t / "s1.sqlite", "--out", t / "out1", "--no-progress"},
                          t / "s1.log");
  const pid_t s2 = test_support::spawn(
      {"env", "SLURM_ARRAY_TASK_ID=5", "SLURM_ARRAY_TASK_MIN=4", "SLURM_ARRAY_TASK_COUNT=2", bin,
       "bench", matrix, "--store", t / "s2.sqlite", "--out", t / "out2", "--no-progress"},
      t / "s2.log");
  ASSERT_EQ(test_support::wait_code(s1), 0) << test_support::read_bytes(t / "s1.log");
  ASSERT_EQ(test_support::wait_code(s2), 0) << test_support::read_bytes(t / "s2.log");
  const auto whole =
      bench(matrix + " --store " + (t / "all.sqlite") + " --out " + (t / "all") + " --jobs 2");
  ASSERT_EQ(whole.rc, 0) << whole.output;

  const auto n1 = store_json(t / "s1.sqlite"), n2 = store_json(t / "s2.sqlite");
  EXPECT_EQ(n1["nights"][0]["shard"], "1/2");
  EXPECT_EQ(n2["nights"][0]["shard"], "2/2");
  ASSERT_EQ(night_cells(n1, 1).size(), 1u);  // cell 0 of the sorted 2 (core)
  EXPECT_EQ(night_cells(n1, 1).begin()->first, "run/urban_grid/core/manifest/cavs3/seed42/steps25");
  ASSERT_EQ(night_cells(n2, 1).size(), 1u);  // cell 1 (late)
  EXPECT_EQ(night_cells(n2, 1).begin()->first, "run/urban_grid/late/manifest/cavs3/seed42/steps25");

  const auto merge =
      test_support::run_coopsim("bench merge " + (t / "merged.sqlite") + " " + (t / "s1.sqlite") +
                                " " + (t / "s2.sqlite") + " --out-report " + (t / "merged_report"));
  ASSERT_EQ(merge.rc, 0) << merge.output;
  const auto merged = store_json(t / "merged.sqlite");
  ASSERT_EQ(merged["nights"].size(), 1u) << merged.dump(1);
  EXPECT_EQ(merged["nights"][0]["shard"], "1,2/2");
  EXPECT_EQ(merged["nights"][0]["status"], "done");
  const auto all = store_json(t / "all.sqlite");
  EXPECT_EQ(merged["nights"][0]["matrix_hash"], all["nights"][0]["matrix_hash"]);
  const auto a = night_cells(all, 1), m = night_cells(merged, 1);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(m.size(), a.size());
  for (const auto& [key, cell] : a) {
    ASSERT_EQ(m.count(key), 1u) << key;
    EXPECT_EQ(m.at(key)["config_hash"], cell["config_hash"]) << key;
    EXPECT_EQ(m.at(key)["status"], "done") << key;
    const auto q = quality(cell);
    EXPECT_GE(q.size(), 8u) << key;
    EXPECT_EQ(quality(m.at(key)), q) << key;  // exactly
  }
  check_junit(t / "merged_report/junit.xml");
  // Merging the same shard again adds nothing new: still one night of two cells.
  const auto again =
      test_support::run_coopsim("bench merge " + (t / "merged.sqlite") + " " + (t / "s2.sqlite"));
  ASSERT_EQ(again.rc, 0) << again.output;
  const auto merged2 = store_json(t / "merged.sqlite");
  EXPECT_EQ(merged2["nights"].size(), 1u);
  EXPECT_EQ(night_cells(merged2, 1).size(), 2u);
  EXPECT_EQ(merged2["nights"][0]["shard"], "1,2/2");
}

}  // namespace
}  // namespace coopsim::jobs::testing
