// The regression check on real nights of one matrix: the first has no baseline, a
// rerun of the same commit flags nothing, a night under the test injection
// (COOPSIM_BENCH_INJECT: CPU time x3, AP x0.8) is flagged with exit 1 in report.md,
// junit.xml and summary.json, and is never the baseline of the next night.
#include <gtest/gtest.h>

#include "bench_test_util.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs::testing {
namespace {

using test_support::TempDir;

TEST(BenchRegression, InjectedRegressionFlaggedCleanRerunNot) {
  TempDir t;
  // Tolerance 1.0: a tiny run's CPU time on a shared machine may move by tens of per
  // cent; the injection triples it.
  const std::string matrix = write_matrix(t.str(), "regress", 1, 25, "tolerance: 1.0\n",
                                          "  timing_checks: [cpu_ms_per_step]\n");
  const std::string common = matrix + " --store " + (t / "s.sqlite") + " --out ";
  const auto first = bench(common + (t / "n1"));
  ASSERT_EQ(first.rc, 0) << first.output;
  EXPECT_NE(first.output.find("against no baseline"), std::string::npos) << first.output;

  const auto second = bench(common + (t / "n2"));
  ASSERT_EQ(second.rc, 0) << second.output;
  EXPECT_NE(second.output.find("0 regressions against night 1"), std::string::npos)
      << second.output;
  const auto clean = check_junit(t / "n2/junit.xml");
  const std::string cell = "bench.regress.run/urban_grid/core/manifest/cavs3/seed42/steps25/";
  ASSERT_EQ(clean.count(cell + "ap50"), 1u);
  ASSERT_EQ(clean.count(cell + "cpu_ms_per_step"), 1u);
  for (const auto& [name, message] : clean) EXPECT_EQ(message, "") << name;

  const auto injected = bench(common + (t / "n3"), "COOPSIM_BENCH_INJECT=slowdown:2,ap_drop:0.2");
  EXPECT_EQ(injected.rc, 1) << injected.output;
  EXPECT_NE(injected.output.find("3 regression(s)"), std::string::npos) << injected.output;
  const auto flagged = check_junit(t / "n3/junit.xml");
  for (const char* m : {"ap50", "ap70", "cpu_ms_per_step"})
    EXPECT_NE(flagged.at(cell + m).find("failure: " + std::string(m)), std::string::npos)
        << m << ": " << flagged.at(cell + m);
  EXPECT_EQ(flagged.at(cell + "seg_iou_road"), "");  // only what was injected
  EXPECT_NE(test_support::read_bytes(t / "n3/report.md")
                .find("TEST INJECTION ACTIVE: COOPSIM_BENCH_INJECT=slowdown:2,ap_drop:0.2"),
            std::string::npos);
  const auto summary = test_support::read_json(t / "n3/summary.json");
  EXPECT_EQ(summary["regressions"].size(), 3u);
  EXPECT_EQ(summary["baseline"], 2);

  // The injected night is no baseline: the next clean night compares with night 2.
  const auto fourth = bench(common + (t / "n4"));
  ASSERT_EQ(fourth.rc, 0) << fourth.output;
  EXPECT_NE(fourth.output.find("0 regressions against night 2"), std::string::npos)
      << fourth.output;
}

}  // namespace
}  // namespace coopsim::jobs::testing
