// The counter-based noise primitives: Gaussian table moments, the inline exp, and the
// uniformity of the hash bits that decide drop-off.
#include <gtest/gtest.h>

#include <cmath>

#include "noise.hpp"

namespace coopsim::raycast {
namespace {

TEST(Noise, InverseNormalCdfKnownQuantiles) {
  EXPECT_NEAR(inverse_normal_cdf(0.5), 0.0, 1e-12);
  EXPECT_NEAR(inverse_normal_cdf(0.975), 1.959963984540054, 1e-8);
  EXPECT_NEAR(inverse_normal_cdf(0.001), -3.090232306167813, 1e-8);
  EXPECT_NEAR(inverse_normal_cdf(0.8413447460685429), 1.0, 1e-8);
}

TEST(Noise, GaussianTableHasTheRequestedMoments) {
  const std::vector<float> t = gaussian_table(0.02);
  ASSERT_EQ(t.size(), 1u << kGaussBits);
  double sum = 0.0, sum2 = 0.0;
  for (float v : t) sum += v, sum2 += double(v) * v;
  const double n = static_cast<double>(t.size());
  EXPECT_NEAR(sum / n, 0.0, 1e-9);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.02 * 0.003);  // truncated tails: -0.2%
  for (std::size_t i = 1; i < t.size(); ++i) ASSERT_LT(t[i - 1], t[i]);
}

TEST(Noise, FastExpMatchesLibm) {
  for (double x = -87.0; x <= 0.0; x += 0.001) {
    const float xf = static_cast<float>(x);
    const double want = std::exp(static_cast<double>(xf));
    // 1e-6 over the intensity range (decay * range <= 10); rounding x log2(e) to
    // float makes it grow to ~4e-6 towards the underflow limit.
    ASSERT_NEAR(fast_exp_neg(xf), want, (x >= -10.0 ? 1e-6 : 5e-6) * want) << x;
  }
}

TEST(Noise, HashBitsAreUniformAndSeedDependent) {
  // Upper 32 bits decide drop-off: the fraction below p * 2^32 must be p.
  const int n = 200000;
  int below = 0, same = 0;
  for (int i = 0; i < n; ++i) {
    const std::uint64_t h = ray_hash(12345, static_cast<std::uint64_t>(i));
    below += (h >> 32) < static_cast<std::uint64_t>(0.1 * 4294967296.0);
    same += h == ray_hash(12346, static_cast<std::uint64_t>(i));
  }
  EXPECT_NEAR(below / double(n), 0.1, 5.0 * std::sqrt(0.09 / n));
  EXPECT_EQ(same, 0);
  EXPECT_EQ(ray_hash(7, 99), ray_hash(7, 99));
  EXPECT_LT(fast_exp_neg(-1000.0f), 2e-38f);  // below -87: the smallest normal float
}

}  // namespace
}  // namespace coopsim::raycast
