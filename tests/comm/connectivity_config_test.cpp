// The connectivity block of a scenario manifest: every key read, errors name file+key.
#include <gtest/gtest.h>

#include "coopsim/comm/connectivity_config.hpp"

using namespace coopsim;
using namespace coopsim::comm;

namespace {

ConnectivityConfig parse(const std::string& text) {
  auto r = YamlReader::load_string(text, "scenario.yaml");
  return load_connectivity(r);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(ConnectivityConfig, DefaultsAreOpv2v) {
  const auto c = parse("");
  EXPECT_EQ(c.range_m, 70.0);
  EXPECT_EQ(c.max_partners, 4u);
  EXPECT_EQ(c.loss.model, LossModel::none);
  EXPECT_EQ(c.latency_steps, 0u);
  EXPECT_EQ(c.budget_bytes_per_step, 0u);
  EXPECT_EQ(c.budget_policy, BudgetPolicy::drop);
  EXPECT_TRUE(c.outages.empty());
}

TEST(ConnectivityConfig, ReadsEveryManifestKey) {
  const auto c = parse(
      "range_m: 50\nmax_partners: 3\n"
      "loss: {model: gilbert_elliott, p: 0.1, p_good_to_bad: 0.05, p_bad_to_good: 0.25,"
      " loss_good: 0.01, loss_bad: 0.9}\n"
      "latency_steps: 2\nbudget_bytes_per_step: 65536\nbudget_policy: lower_ratio\n"
      "outages:\n  - {cav: cav_3, begin_step: 100, end_step: 200}\n"
      "  - {cav: '*', begin_step: 5, end_step: 6}\n"
      "  - {area: [0, -10, 50.5, 10], begin_step: 0, end_step: 50}\n");
  EXPECT_EQ(c.range_m, 50.0);
  EXPECT_EQ(c.max_partners, 3u);
  EXPECT_EQ(c.loss.model, LossModel::gilbert_elliott);
  EXPECT_EQ(c.loss.p, 0.1);
  EXPECT_EQ(c.loss.p_good_to_bad, 0.05);
  EXPECT_EQ(c.loss.p_bad_to_good, 0.25);
  EXPECT_EQ(c.loss.loss_good, 0.01);
  EXPECT_EQ(c.loss.loss_bad, 0.9);
  EXPECT_EQ(c.latency_steps, 2u);
  EXPECT_EQ(c.budget_bytes_per_step, 65536u);
  EXPECT_EQ(c.budget_policy, BudgetPolicy::lower_ratio);
  ASSERT_EQ(c.outages.size(), 3u);
  EXPECT_EQ(c.outages[0].cav, "cav_3");
  EXPECT_EQ(c.outages[0].begin_step, 100);
  EXPECT_EQ(c.outages[0].end_step, 200);
  EXPECT_EQ(c.outages[1].cav, "*");
  EXPECT_TRUE(c.outages[2].is_area);
  EXPECT_EQ(c.outages[2].ymin_m, -10.0);
  EXPECT_EQ(c.outages[2].xmax_m, 50.5);
}

TEST(ConnectivityConfig, BadValuesNameFileAndKey) {
  EXPECT_NE(error_of("range_m: -1\n").find("scenario.yaml: range_m"), std::string::npos);
  EXPECT_NE(error_of("rnage_m: 5\n").find("rnage_m: unknown key"), std::string::npos);
  EXPECT_NE(error_of("loss: {model: bernouli}\n").find("loss.model"), std::string::npos);
  EXPECT_NE(error_of("loss: {model: bernoulli, p: 1.5}\n").find("loss.p"), std::string::npos);
  EXPECT_NE(error_of("loss: {pp: 1}\n").find("loss.pp: unknown key"), std::string::npos);
  EXPECT_NE(error_of("budget_policy: shrink\n").find("budget_policy"), std::string::npos);
  EXPECT_NE(error_of("latency_steps: 1001\n").find("latency_steps"), std::string::npos);
  EXPECT_NE(error_of("outages: [{cav: a, area: [0, 0, 1, 1], begin_step: 0, end_step: 1}]\n")
                .find("outages[0].cav"),
            std::string::npos);
  EXPECT_NE(
      error_of("outages: [{cav: a, begin_step: 5, end_step: 5}]\n").find("outages[0].end_step"),
      std::string::npos);
  EXPECT_NE(error_of("outages: [{area: [0, 0, 1], begin_step: 0, end_step: 1}]\n")
                .find("outages[0].area"),
            std::string::npos);
  EXPECT_NE(error_of("outages: [{cav: a, end_step: 1}]\n").find("outages[0].begin_step"),
            std::string::npos);
  EXPECT_NE(error_of("outages: [{cav: a, begin_step: 0, end_step: 1, why: x}]\n")
                .find("outages[0].why: unknown key"),
            std::string::npos);
}

TEST(ConnectivityConfig, CommandLineOverrides) {
  ConnectivityConfig c;
  ConnectivityOverrides o;
  o.range_m = 120;
  o.loss_p = 0.3;
  o.latency_steps = 3;
  o.budget_bytes_per_step = 50000;
  apply_overrides(c, o, "--connectivity");
  EXPECT_EQ(c.range_m, 120.0);
  EXPECT_EQ(c.loss.model, LossModel::bernoulli);
  EXPECT_EQ(c.loss.p, 0.3);
  EXPECT_EQ(c.latency_steps, 3u);
  EXPECT_EQ(c.budget_bytes_per_step, 50000u);
  ConnectivityOverrides bad;
  bad.loss_p = 2.0;
  try {
    apply_overrides(c, bad, "--loss");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--loss: loss"), std::string::npos) << e.what();
  }
}

TEST(ConnectivityConfig, NanInTheManifestNamesTheManifestKeyNotTheCommandLine) {
  // Before: a NaN range passed the loader's limits and was reported later by the
  // command-line override check as "command line: range_m: must be in [0, 10000]".
  EXPECT_EQ(error_of("range_m: .nan\n"),
            "scenario.yaml: range_m: value '.nan' is not a finite number");
  EXPECT_EQ(error_of("loss: {model: bernoulli, p: .nan}\n"),
            "scenario.yaml: loss.p: value '.nan' is not a finite number");
}
