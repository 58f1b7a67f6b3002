// The turbulence generator's variances against the specified intensities,
// its repeatability, its snapshot, and its allocation-free step; the scale
// lengths and intensities against MIL-F-8785C's formulas and table.
#include <gtest/gtest.h>

#include <cmath>

#include "support/allocation_counter.h"
#include "turbulence_test_support.h"

namespace pheagle::weather::test {
namespace {

constexpr double kSpan_ft = 33.4;
constexpr double kAirspeed_fps = 175.0;
constexpr double kDt_s = 0.05;

// The integral of a one-sided spectrum over 0 .. inf (trapezoids in log
// omega, 1e-6 .. 1e6 rad/s): the variance, by a route that shares nothing
// with the generator's Lyapunov-like discretization.
std::array<double, 6> integrated_variance(const std::function<GustSpectra(double)>& phi) {
  std::array<double, 6> sum{};
  const int n = 24000;
  const double t0 = std::log(1e-6), t1 = std::log(1e6), h = (t1 - t0) / n;
  for (int i = 0; i <= n; ++i) {
    const double w = std::exp(t0 + i * h);
    const auto a = as_array(phi(w));
    const double weight = (i == 0 || i == n) ? 0.5 : 1.0;
    for (std::size_t c = 0; c < 6; ++c) sum[c] += weight * a[c] * w * h;
  }
  return sum;
}

std::array<double, 6> measured_variance(const TurbulenceModel& m, int seeds, std::size_t samples) {
  std::array<double, 6> var{};
  for (int s = 0; s < seeds; ++s) {
    const GustRecord rec = record_turbulence(m, 77 + static_cast<std::uint64_t>(s), samples);
    for (std::size_t c = 0; c < 6; ++c) {
      double sum2 = 0;
      for (const double x : rec[c]) sum2 += x * x;  // zero-mean process
      var[c] += sum2 / static_cast<double>(samples) / seeds;
    }
  }
  return var;
}

// 16 seeds x 8000 s: the relative standard error of a variance is about
// sqrt(2 T / T_record / seeds) = 0.8% for u (T = L_u/V = 4.1 s), less for
// the others; 4% is four of those.
TEST(TurbulenceGenerator, DrydenVariancesAreTheSpecifiedIntensities) {
  const TurbulenceScales s =
      turbulence_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kModerate, 200.0);
  const TurbulenceFilters f = turbulence_filters(TurbulenceForm::kDryden, s, kAirspeed_fps, kSpan_ft);
  const auto var = measured_variance(make_turbulence_model(f, kDt_s), 16, 160000);
  EXPECT_NEAR(var[0] / (s.sigma_u_fps * s.sigma_u_fps), 1.0, 0.04);
  EXPECT_NEAR(var[1] / (s.sigma_v_fps * s.sigma_v_fps), 1.0, 0.04);
  EXPECT_NEAR(var[2] / (s.sigma_w_fps * s.sigma_w_fps), 1.0, 0.04);
  const auto expected = integrated_variance([&](double w) {
    return turbulence_spectra(TurbulenceForm::kDryden, s, kAirspeed_fps, kSpan_ft, w);
  });
  EXPECT_NEAR(expected[0] / (s.sigma_u_fps * s.sigma_u_fps), 1.0, 1e-4);  // the integral itself
  for (std::size_t c = 3; c < 6; ++c) EXPECT_NEAR(var[c] / expected[c], 1.0, 0.04) << c;
}

// At 5000 ft (medium altitude, the table) with a coarse 0.1 s step: exact
// discretization keeps the variance at any step size. 16 seeds x 20000 s;
// L/V = 10 s here, so the standard error is about 1.1%; 6% allows for the
// longer correlation of the von Karman filters' lightly damped poles.
TEST(TurbulenceGenerator, VonKarmanVariancesAtAltitudeWithACoarseStep) {
  const TurbulenceScales s =
      turbulence_scales(TurbulenceForm::kVonKarman, TurbulenceSeverity::kSevere, 5000.0);
  const TurbulenceFilters f =
      turbulence_filters(TurbulenceForm::kVonKarman, s, 250.0, kSpan_ft);
  const auto var = measured_variance(make_turbulence_model(f, 0.1), 16, 200000);
  const auto expected = integrated_variance([&](double w) { return filter_spectra(f, w); });
  for (std::size_t c = 0; c < 6; ++c) EXPECT_NEAR(var[c] / expected[c], 1.0, 0.06) << c;
  // The rational approximation's variance against sigma^2 (the exact von
  // Karman spectrum integrates to sigma^2): within 5%.
  EXPECT_NEAR(expected[0] / (s.sigma_u_fps * s.sigma_u_fps), 1.0, 0.05);
  EXPECT_NEAR(expected[2] / (s.sigma_w_fps * s.sigma_w_fps), 1.0, 0.05);
}

TEST(TurbulenceGenerator, SameSeedSameGustsAndASnapshotResumesExactly) {
  const TurbulenceScales s =
      turbulence_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kLight, 500.0);
  const TurbulenceModel m =
      make_turbulence_model(turbulence_filters(TurbulenceForm::kDryden, s, kAirspeed_fps, kSpan_ft), kDt_s);
  TurbulenceState a = make_turbulence_state(42), b = make_turbulence_state(42),
                  c = make_turbulence_state(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const GustSample ga = turbulence_step(m, a), gb = turbulence_step(m, b), gc = turbulence_step(m, c);
    ASSERT_EQ(ga.w_fps, gb.w_fps);
    ASSERT_EQ(ga.q_radps, gb.q_radps);
    differs = differs || ga.w_fps != gc.w_fps;
  }
  EXPECT_TRUE(differs);
  const TurbulenceState snapshot = a;  // a plain copy is the whole state
  const GustSample next = turbulence_step(m, a);
  TurbulenceState resumed = snapshot;
  const GustSample again = turbulence_step(m, resumed);
  EXPECT_EQ(next.u_fps, again.u_fps);
  EXPECT_EQ(next.p_radps, again.p_radps);
  EXPECT_EQ(next.r_radps, again.r_radps);
}

TEST(TurbulenceGenerator, StepAllocatesNothing) {
  const TurbulenceScales s =
      turbulence_scales(TurbulenceForm::kVonKarman, TurbulenceSeverity::kModerate, 3000.0);
  const TurbulenceModel m =
      make_turbulence_model(turbulence_filters(TurbulenceForm::kVonKarman, s, 200.0, kSpan_ft), kDt_s);
  TurbulenceState st = make_turbulence_state(1);
  double sink = 0;
  pheagle::testing::AllocationCounter counter;
  for (int i = 0; i < 1000; ++i) sink += turbulence_step(m, st).q_radps;
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

// MIL-F-8785C 3.7.2.3: at 1000 ft the low-altitude model has L_u = L_v =
// L_w = 1000 ft and sigma_u = sigma_v = sigma_w (0.177 + 0.823 = 1).
TEST(TurbulenceScalesTest, LowAltitudeFormulasMeetTheirOwnBoundary) {
  const TurbulenceScales s = low_altitude_scales(1000.0, 30 * 1.6878098571);
  EXPECT_NEAR(s.lu_ft, 1000.0, 1e-9);
  EXPECT_NEAR(s.lw_ft, 1000.0, 1e-9);
  EXPECT_NEAR(s.sigma_u_fps, s.sigma_w_fps, 1e-12);
  EXPECT_NEAR(s.sigma_w_fps, 5.0634, 1e-3);  // 0.1 x 30 kt
  // 200 ft: L_u = 200 / 0.3416^1.2 = 725.7 ft, sigma_u / sigma_w = 1 / 0.3416^0.4 = 1.537.
  const TurbulenceScales t = low_altitude_scales(200.0, 30 * 1.6878098571);
  EXPECT_NEAR(t.lu_ft, 725.7, 0.1);
  EXPECT_NEAR(t.sigma_u_fps / t.sigma_w_fps, 1.5373, 1e-3);
}

TEST(TurbulenceScalesTest, HighAltitudeFromTheExceedanceTable) {
  // Table points: moderate 10.6 ft/s at 3750 ft, severe 23.6 at 7500, light 4.6 at 15000.
  EXPECT_DOUBLE_EQ(high_altitude_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kModerate, 3750).sigma_w_fps, 10.6);
  EXPECT_DOUBLE_EQ(high_altitude_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kSevere, 7500).sigma_u_fps, 23.6);
  EXPECT_DOUBLE_EQ(high_altitude_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kLight, 15000).sigma_v_fps, 4.6);
  // Between points, linear: moderate at 5000 ft = 10.6 - 0.5 x 1250/3750.
  EXPECT_NEAR(high_altitude_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kModerate, 5000).sigma_w_fps,
              10.6 - 0.5 / 3.0, 1e-12);
  EXPECT_EQ(high_altitude_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kLight, 5000).lu_ft, 1750.0);
  EXPECT_EQ(high_altitude_scales(TurbulenceForm::kVonKarman, TurbulenceSeverity::kLight, 5000).lw_ft, 2500.0);
}

TEST(TurbulenceScalesTest, BlendedBetween1000And2000FeetContinuously) {
  for (const auto form : {TurbulenceForm::kDryden, TurbulenceForm::kVonKarman}) {
    const auto sev = TurbulenceSeverity::kModerate;
    const TurbulenceScales lo = turbulence_scales(form, sev, 1000.0);
    const TurbulenceScales lo_up = turbulence_scales(form, sev, 1000.0 + 1e-6);
    const TurbulenceScales hi = turbulence_scales(form, sev, 2000.0);
    const TurbulenceScales hi_down = turbulence_scales(form, sev, 2000.0 - 1e-6);
    const TurbulenceScales mid = turbulence_scales(form, sev, 1500.0);
    EXPECT_NEAR(lo.sigma_w_fps, lo_up.sigma_w_fps, 1e-6);
    EXPECT_NEAR(hi.lu_ft, hi_down.lu_ft, 1e-3);
    EXPECT_NEAR(mid.lw_ft, 0.5 * (1000.0 + hi.lw_ft), 1e-9);
    EXPECT_NEAR(mid.sigma_w_fps, 0.5 * (lo.sigma_w_fps + hi.sigma_w_fps), 1e-9);
  }
}

}  // namespace
}  // namespace pheagle::weather::test
