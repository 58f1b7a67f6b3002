// The ziggurat normals (fdm/weather/normal_rng.h) against the standard
// normal distribution: moments and the CDF at points from the body to the
// tail (the tail beyond 3.44 comes from its own rejection sampler).
#include "fdm/weather/normal_rng.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace pheagle::weather {
namespace {

// 4e6 draws: the binomial standard error of a CDF value p is
// sqrt(p (1 - p) / n) <= 2.5e-4; each is checked to 5 of those.
TEST(NormalRng, MomentsAndCdfAreTheStandardNormal) {
  NormalRngState r = seed_normal_rng(2026);
  const int n = 4000000;
  const std::array<double, 9> points = {-4.0, -3.44, -2.0, -1.0, 0.0, 0.5, 1.5, 3.0, 3.6};
  std::array<int, 9> below{};
  double sum = 0, sum2 = 0, sum4 = 0;
  for (int k = 0; k < n; ++k) {
    const double x = next_normal(r);
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    for (std::size_t i = 0; i < points.size(); ++i) below[i] += x < points[i];
  }
  EXPECT_NEAR(sum / n, 0.0, 5 * std::sqrt(1.0 / n));
  EXPECT_NEAR(sum2 / n, 1.0, 5 * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum4 / n, 3.0, 5 * std::sqrt(96.0 / n));  // var(x^4) = 105 - 9
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double p = 0.5 * std::erfc(-points[i] / std::sqrt(2.0));
    const double se = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(static_cast<double>(below[i]) / n, p, 5 * se + 1e-7) << "P(X < " << points[i] << ")";
  }
}

TEST(NormalRng, SeedsGiveRepeatableAndDistinctStreams) {
  NormalRngState a = seed_normal_rng(5), b = seed_normal_rng(5), c = seed_normal_rng(6);
  int same = 0;
  for (int k = 0; k < 1000; ++k) {
    const double x = next_normal(a);
    ASSERT_EQ(x, next_normal(b));
    same += x == next_normal(c);
  }
  EXPECT_EQ(same, 0);
}

}  // namespace
}  // namespace pheagle::weather
