#include "analysis/fft.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "support/allocation_counter.h"

namespace pheagle::analysis {
namespace {

// Powers of two and not: FFTW factors any length (the radix-2 code it
// replaced asserted on 12, 100 and 1000).
TEST(Fft, MatchesDirectDft) {
  for (std::size_t n : {1U, 2U, 8U, 12U, 64U, 100U, 1000U, 1024U}) {
    std::vector<std::complex<double>> x(n);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = {std::sin(0.37 * static_cast<double>(i)) + 0.1 * static_cast<double>(i % 5),
              std::cos(1.3 * static_cast<double>(i))};
    }
    std::vector<std::complex<double>> fx = x;
    fft_inplace(fx);
    for (std::size_t k = 0; k < n; ++k) {
      std::complex<double> sum = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double a = -2.0 * std::numbers::pi * static_cast<double>(k * i) / static_cast<double>(n);
        sum += x[i] * std::complex<double>(std::cos(a), std::sin(a));
      }
      EXPECT_NEAR(std::abs(fx[k] - sum), 0.0, 1e-9 * static_cast<double>(n)) << n << " " << k;
    }
  }
}

// A pure tone at bin 3 of 10 lands in bins 3 and 7 only, with amplitude N/2
// (cos = (e^{i} + e^{-i}) / 2): an analytic check, no reference DFT.
TEST(Fft, CosineLandsInItsTwoBins) {
  const std::size_t n = 10;
  std::vector<std::complex<double>> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = std::cos(2.0 * std::numbers::pi * 3.0 * static_cast<double>(i) / static_cast<double>(n));
  }
  fft_inplace(x);
  for (std::size_t k = 0; k < n; ++k) {
    const double expected = (k == 3 || k == 7) ? 5.0 : 0.0;
    EXPECT_NEAR(x[k].real(), expected, 1e-12) << k;
    EXPECT_NEAR(x[k].imag(), 0.0, 1e-12) << k;
  }
}

// A plan is made once; each transform through it allocates nothing.
TEST(Fft, PlannedForwardAllocatesNothing) {
  FftPlan plan(256);
  std::vector<std::complex<double>> x(256, {1.0, 0.0});
  std::size_t count = 0;
  {
    const pheagle::testing::AllocationCounter counter;
    for (int rep = 0; rep < 10; ++rep) plan.forward(x);
    count = counter.count();
  }
  EXPECT_EQ(count, 0U);
  EXPECT_EQ(plan.size(), 256U);
}

TEST(Fft, NextPow2) {
  EXPECT_EQ(next_pow2(1), 1U);
  EXPECT_EQ(next_pow2(3), 4U);
  EXPECT_EQ(next_pow2(1024), 1024U);
  EXPECT_EQ(next_pow2(1025), 2048U);
}

}  // namespace
}  // namespace pheagle::analysis
