// `coopsim stress` usage: bad --cavs lists and out-of-range options are usage errors
// (exit 2, naming the option) before anything runs; a scenario that cannot give the
// CAVs asked for is an error naming its cavs key.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/jobs/stress.hpp"
#include "coopsim/test_support/paths.hpp"
#include "coopsim/test_support/process.hpp"
#include "coopsim/test_support/temp_dir.hpp"

namespace coopsim::jobs {
namespace {

TEST(StressConfig, CavListsParseAscendingCounts) {
  EXPECT_EQ(parse_cav_counts("1,2,4,8,16,32,64"), (std::vector<int>{1, 2, 4, 8, 16, 32, 64}));
  EXPECT_EQ(parse_cav_counts("3"), (std::vector<int>{3}));
  for (const char* bad : {"", "0", "1,,2", "2,1", "4,4", "a", "1,2,", "-1", "121", "1.5", " 1",
                          "99999999999999999999"}) {
    try {
      parse_cav_counts(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_EQ(e.where(), "--cavs") << bad;
    }
  }
}

TEST(StressConfig, OutOfRangeSettingsAreUsageErrors) {
  const auto usage_error_on = [](auto change, const char* option) {
    StressConfig c;
    c.scenario = "s.yaml";
    change(c);
    try {
      c.check();
      ADD_FAILURE() << option << " accepted";
    } catch (const UsageError& e) {
      EXPECT_EQ(e.where(), option);
    }
  };
  usage_error_on([](StressConfig& c) { c.steps = 1; }, "--steps");
  usage_error_on([](StressConfig& c) { c.warmup_steps = c.steps; }, "--warmup-steps");
  usage_error_on([](StressConfig& c) { c.agent_processes = 0; }, "--agent-processes");
  usage_error_on([](StressConfig& c) { c.hosts = 3; }, "--hosts");  // 1 agent process
  usage_error_on([](StressConfig& c) { c.cavs = {4, 2}; }, "--cavs");
  usage_error_on([](StressConfig& c) { c.domain_id = 233; }, "--domain");
  StressConfig ok;
  ok.scenario = "s.yaml";
  EXPECT_NO_THROW(ok.check());
}

TEST(StressConfig, ScenarioWithTooFewCavIdsIsAnErrorNamingItsCavs) {
  StressConfig c;
  c.scenario = test_support::scenario_manifest("urban_grid");  // 5 ids
  c.cavs = {2, 8};
  c.out_dir = test_support::fresh_dir("jobs", "stress_few_ids");
  try {
    run_stress(c);
    ADD_FAILURE() << "ran with 8 of 5 CAVs";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cavs"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lists 5 CAV ids"), std::string::npos) << e.what();
  }
}

TEST(StressCli, BadCavListsExit2NamingTheOption) {
  const std::string s = test_support::scenario_manifest("city_500_stress");
  for (const char* bad : {"2,1", "0", "1,,2", "x"}) {
    const auto r = test_support::run_coopsim("stress " + s + " --cavs '" + bad + "' --out " +
                                             test_support::fresh_dir("jobs", "stress_cli"));
    EXPECT_EQ(r.rc, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--cavs"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace coopsim::jobs
