// The generated turbulence against the analytic Dryden and von Karman
// spectra of MIL-F-8785C over two decades of frequency, for all six
// components, averaged over 16 seeds.
//
// Flight condition: the Navion (b = 33.4 ft) at 175 ft/s, 200 ft, moderate
// turbulence: L_w = 200 ft, L_u = L_v = 726 ft, so the spectra bend at
// V/L_u = 0.24, V/L_w = 0.88 and (rotational lags) 4.1 and 5.5 rad/s, all
// inside the tested 0.1 .. 10 rad/s. Step 0.05 s (Nyquist 63 rad/s; the
// analytic spectra are folded at the sampling rate, as sampling does).
//
// Tolerance per band: 4 times the band's expected relative standard error
// (computed from the number of segments and independent bins: 3.6% at the
// lowest band, under 1% above 2 rad/s) plus 2% for the Hann window's
// leakage where the spectrum curves: a correct generator fails this by
// chance less than once in 10^4 bands, and a filter with a wrong scale
// length or gain by 10% fails it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "turbulence_test_support.h"

namespace pheagle::weather::test {
namespace {

constexpr double kSpan_ft = 33.4;
constexpr double kAirspeed_fps = 175.0;
constexpr double kAlt_ft = 200.0;
constexpr double kDt_s = 0.05;
constexpr const char* kNames[6] = {"u_g", "v_g", "w_g", "p_g", "q_g", "r_g"};

void expect_within_tolerance(const SpectrumComparison& cmp) {
  ASSERT_GE(cmp.band_centre_radps.size(), 15u);
  for (std::size_t c = 0; c < 6; ++c) {
    double worst = 0;  // in units of the band's tolerance
    for (std::size_t b = 0; b < cmp.band_centre_radps.size(); ++b) {
      const double tol = 4 * cmp.standard_error[b] + 0.02;
      EXPECT_NEAR(cmp.ratio[c][b], 1.0, tol)
          << kNames[c] << " at " << cmp.band_centre_radps[b] << " rad/s";
      worst = std::max(worst, std::abs(cmp.ratio[c][b] - 1.0) / tol);
    }
    std::printf("%s: worst band deviation %.2f of its tolerance\n", kNames[c], worst);
  }
}

TEST(TurbulenceSpectrum, DrydenFiltersAreTheAnalyticSpectraExactly) {
  const TurbulenceScales s =
      turbulence_scales(TurbulenceForm::kDryden, TurbulenceSeverity::kModerate, kAlt_ft);
  const TurbulenceFilters f = turbulence_filters(TurbulenceForm::kDryden, s, kAirspeed_fps, kSpan_ft);
  for (const double w : analysis::log_grid(0.001, 1000, 61)) {
    const auto h2 = as_array(filter_spectra(f, w));
    const auto phi = as_array(turbulence_spectra(TurbulenceForm::kDryden, s, kAirspeed_fps, kSpan_ft, w));
    for (std::size_t c = 0; c < 6; ++c) EXPECT_NEAR(h2[c] / phi[c], 1.0, 1e-12) << kNames[c] << " " << w;
  }
}

// Generated (Welch, 16 seeds x 8000 s, 400 s windows) against `phi`, 0.1 .. 10 rad/s.
void expect_generated_spectra_match(TurbulenceForm form, bool against_filters) {
  const TurbulenceScales s = turbulence_scales(form, TurbulenceSeverity::kModerate, kAlt_ft);
  const TurbulenceFilters f = turbulence_filters(form, s, kAirspeed_fps, kSpan_ft);
  const TurbulenceModel m = make_turbulence_model(f, kDt_s);
  const auto phi = [&](double w) {
    return against_filters ? filter_spectra(f, w)
                           : turbulence_spectra(form, s, kAirspeed_fps, kSpan_ft, w);
  };
  expect_within_tolerance(compare_spectra(m, phi, 16, 160000, 400.0, 0.1, 10.0, 21));
}

TEST(TurbulenceSpectrum, DrydenGeneratedSpectraMatchTheStandardOverTwoDecades) {
  expect_generated_spectra_match(TurbulenceForm::kDryden, false);
}

// The generator reproduces its (approximate) von Karman filters to the same
// tolerance as the Dryden ones ...
TEST(TurbulenceSpectrum, VonKarmanGeneratedSpectraMatchTheirFilters) {
  expect_generated_spectra_match(TurbulenceForm::kVonKarman, true);
}

// ... and those filters follow the exact von Karman spectrum (its 5/3 power
// law) within the approximation error of MIL-HDBK-1797's rational forms:
// 1 dB (26%) over two decades centred on each component's break frequency
// V/L (0.1 V/L .. 10 V/L; q_g and r_g with w_g's and v_g's). Farther up the
// approximations fall as omega^-2 instead of omega^-5/3 (1.3 dB low for u_g
// at 40 V/L_u): a known limit of the standard's filters.
TEST(TurbulenceSpectrum, VonKarmanFiltersFollowTheExactSpectrumWithin1dB) {
  const TurbulenceScales s =
      turbulence_scales(TurbulenceForm::kVonKarman, TurbulenceSeverity::kModerate, kAlt_ft);
  const TurbulenceFilters f =
      turbulence_filters(TurbulenceForm::kVonKarman, s, kAirspeed_fps, kSpan_ft);
  const std::array<double, 6> scale_ft = {s.lu_ft, s.lv_ft, s.lw_ft, s.lw_ft, s.lw_ft, s.lv_ft};
  double worst_db = 0;
  for (std::size_t c = 0; c < 6; ++c) {
    const double brk = kAirspeed_fps / scale_ft[c];
    for (const double w : analysis::log_grid(0.1 * brk, 10 * brk, 41)) {
      const double h2 = as_array(filter_spectra(f, w))[c];
      const double phi =
          as_array(turbulence_spectra(TurbulenceForm::kVonKarman, s, kAirspeed_fps, kSpan_ft, w))[c];
      const double db = 10 * std::log10(h2 / phi);
      worst_db = std::max(worst_db, std::abs(db));
      EXPECT_LT(std::abs(db), 1.0) << kNames[c] << " at " << w << " rad/s";
    }
  }
  RecordProperty("worst_deviation_db", std::to_string(worst_db));
}

}  // namespace
}  // namespace pheagle::weather::test
