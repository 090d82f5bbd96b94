// COOPSIM_MAX_ISA through the built binary: read once at start, a bad value or a level
// the CPU lacks is a usage error naming the variable, and the cap reaches libtorch's
// own dispatch variables (shown by `coopsim version`).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

#include "coopsim/common/cpu_isa.hpp"

namespace {

struct Result {
  int rc = -1;
  std::string out;
};

Result coopsim(const std::string& env, const std::string& args) {
  const std::string cmd =
      env + " " + std::string(COOPSIM_BINARY_DIR) + "/bin/coopsim " + args + " 2>&1";
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

TEST(CpuIsaCli, UnknownLevelIsAUsageErrorNamingTheVariable) {
  const Result r = coopsim("COOPSIM_MAX_ISA=sse9", "version");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("COOPSIM_MAX_ISA"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sse9"), std::string::npos) << r.out;
}

TEST(CpuIsaCli, PortableCapReachesEveryLibrary) {
  const Result r = coopsim(
      "env -u ATEN_CPU_CAPABILITY -u ONEDNN_MAX_CPU_ISA COOPSIM_MAX_ISA=portable", "version");
  ASSERT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("in use portable (COOPSIM_MAX_ISA)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("aten default"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("onednn SSE41"), std::string::npos) << r.out;
}

TEST(CpuIsaCli, UnsetMeansTheCpusBest) {
  const Result r = coopsim("env -u COOPSIM_MAX_ISA", "version");
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string best = coopsim::cpu_isa_name(coopsim::cpu_isa_detected());
  EXPECT_NE(r.out.find("in use " + best), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("(COOPSIM_MAX_ISA)"), std::string::npos) << r.out;
}

TEST(CpuIsaCli, LevelTheCpuLacksIsRefused) {
  if (coopsim::cpu_has_isa(coopsim::CpuIsa::kAvx512)) {
    GTEST_SKIP() << "this CPU has AVX-512: no level above it to refuse";
  }
  const Result r = coopsim("COOPSIM_MAX_ISA=avx512", "version");
  EXPECT_EQ(r.rc, 2) << r.out;
  EXPECT_NE(r.out.find("this CPU has no avx512"), std::string::npos) << r.out;
}

}  // namespace
