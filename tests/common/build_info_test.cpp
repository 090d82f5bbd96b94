#include "coopsim/common/build_info.hpp"

#include <gtest/gtest.h>

#include <regex>

namespace coopsim {
namespace {

// Built inside a git checkout, the commit is known: 40 hex digits, with
// "+dirty" exactly when the tree had uncommitted changes.
TEST(BuildInfo, TheCommitIsAGitHash) {
  if (build_commit_hash() == "unknown") GTEST_SKIP() << "built outside a git checkout";
  EXPECT_TRUE(std::regex_match(build_commit_hash(), std::regex("[0-9a-f]{40}")))
      << build_commit_hash();
  EXPECT_EQ(build_commit(), build_commit_hash() + (build_tree_dirty() ? "+dirty" : ""));
}

TEST(BuildInfo, TheMachineIsDescribedAndItsFingerprintIsStable) {
  const MachineInfo m = machine_info();
  EXPECT_GT(m.cores, 0);
  EXPECT_GT(m.memory_bytes, std::uint64_t(1) << 28);
  EXPECT_FALSE(m.cpu_model.empty());
  EXPECT_TRUE(std::regex_match(machine_fingerprint(m), std::regex("[0-9a-f]{16}")));
  EXPECT_EQ(machine_fingerprint(m), machine_fingerprint());
  MachineInfo other = m;
  other.hostname = "elsewhere";  // a runner of the same kind
  EXPECT_EQ(machine_fingerprint(other), machine_fingerprint(m));
  other.cores = m.cores + 1;
  EXPECT_NE(machine_fingerprint(other), machine_fingerprint(m));
}

}  // namespace
}  // namespace coopsim
