// The one table of method names (common/method_names.hpp) that core_model's enum and
// the server's run fields both read.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "coopsim/common/method_names.hpp"

namespace coopsim {
namespace {

TEST(MethodNames, ModelMethodsInEnumOrderThenGroundTruthMethods) {
  // Index = core_model::Method value; checkpoints and run stores carry these strings.
  const std::array<std::string_view, 10> model = {"none",     "early",        "late",    "fcooper",
                                                  "core",     "core_norecon", "attfuse", "v2vnet",
                                                  "disconet", "where2comm"};
  EXPECT_EQ(kModelMethodNames, model);
  const std::array<std::string_view, 2> gt = {"gt", "gt-perturbed"};
  EXPECT_EQ(kGtMethodNames, gt);
}

TEST(MethodNames, EveryNameIsKnownOnceAndNothingElse) {
  std::set<std::string_view> all;
  for (const auto m : kModelMethodNames) EXPECT_TRUE(all.insert(m).second) << m;
  for (const auto m : kGtMethodNames) EXPECT_TRUE(all.insert(m).second) << m;
  for (const auto m : all) EXPECT_TRUE(is_method_name(m)) << m;
  for (const char* bad : {"", "Core", "core ", "gt_perturbed", "random"})
    EXPECT_FALSE(is_method_name(bad)) << bad;
}

// The list the CLI prints in help texts and errors is the table, in its order.
TEST(MethodNames, ListForHelpAndErrorsIsTheTable) {
  const std::string models =
      "none, early, late, fcooper, core, core_norecon, attfuse, v2vnet, disconet, where2comm";
  EXPECT_EQ(method_name_list(false), models);
  EXPECT_EQ(method_name_list(true), "gt, gt-perturbed, " + models);
}

}  // namespace
}  // namespace coopsim
