// The instruction-set levels: names round-trip, unknown names are usage errors, the
// order is portable < avx2 < avx512, and Embree gets a cap only below the CPU's best.
#include "coopsim/common/cpu_isa.hpp"

#include <gtest/gtest.h>

#include "coopsim/common/error.hpp"

namespace coopsim {
namespace {

TEST(CpuIsa, NamesRoundTrip) {
  for (CpuIsa isa : {CpuIsa::kPortable, CpuIsa::kAvx2, CpuIsa::kAvx512})
    EXPECT_EQ(cpu_isa_from_name(cpu_isa_name(isa), "test"), isa);
  EXPECT_THROW(cpu_isa_from_name("AVX2", "test"), UsageError);
  EXPECT_THROW(cpu_isa_from_name("", "test"), UsageError);
}

TEST(CpuIsa, PortableIsAlwaysThereAndLevelsAreOrdered) {
  EXPECT_TRUE(cpu_has_isa(CpuIsa::kPortable));
  EXPECT_TRUE(cpu_has_isa(cpu_isa_detected()));
  if (cpu_has_isa(CpuIsa::kAvx512)) {
    EXPECT_TRUE(cpu_has_isa(CpuIsa::kAvx2));
  }
  EXPECT_LE(static_cast<int>(cpu_isa_in_use()), static_cast<int>(cpu_isa_detected()));
}

TEST(CpuIsa, EmbreeCapOnlyBelowTheBest) {
  EXPECT_EQ(embree_isa_config(cpu_isa_detected()), "");
  EXPECT_EQ(embree_isa_config(CpuIsa::kPortable).empty(), cpu_isa_detected() == CpuIsa::kPortable);
  if (cpu_isa_detected() == CpuIsa::kAvx512) {
    EXPECT_EQ(embree_isa_config(CpuIsa::kAvx2), "max_isa=avx2");
  }
}

TEST(CpuIsa, ReportNamesTheCpuAndTheLevels) {
  const std::string r = cpu_isa_report();
  EXPECT_NE(r.find(cpu_model_name()), std::string::npos) << r;
  EXPECT_NE(r.find(std::string("detected ") + cpu_isa_name(cpu_isa_detected())), std::string::npos)
      << r;
}

}  // namespace
}  // namespace coopsim
