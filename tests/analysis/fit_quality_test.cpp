// The warnings `pheagle sweep` and `identify` print about a fit: CIFER's
// J > 100 rule, poor coherence, modes outside the band (issue 15: a Navion
// fit of wn 246499 rad/s, zeta 16231, J 247 came out with no word).
#include "analysis/fit_quality.h"

#include <complex>

#include <gtest/gtest.h>

namespace pheagle::analysis {
namespace {

// An exact second-order response, 36.3271 / (s^2 + 8.2998 s + 36.3271) (the
// thesis's C172 case), with the given coherence everywhere.
FrequencyResponse c172(double coherence) {
  FrequencyResponse r;
  r.freq_radps = log_grid(0.2, 12.0, 60);
  for (double w : r.freq_radps) {
    const std::complex<double> s(0.0, w);
    r.h.push_back(36.3271 / (s * s + 8.2998 * s + 36.3271));
    r.coherence.push_back(coherence);
  }
  return r;
}

bool mentions(const std::vector<std::string>& ws, const std::string& text) {
  for (const auto& w : ws)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(FitQuality, AGoodFitHasNoWarning) {
  Identification id;
  id.response = c172(0.99);
  id.fit = fit_transfer_function(id.response);
  EXPECT_LT(id.fit.cost, 1.0);
  EXPECT_TRUE(fit_quality_warnings(id, {}, 0.2, 12.0).empty());
}

TEST(FitQuality, CostAboveOneHundredIsCalledUnacceptable) {
  // A first-order model of a second-order response: the phase misses by up to
  // 90 deg at the top of the band, so J is far above CIFER's 100.
  Identification id;
  id.response = c172(0.99);
  FitOptions o;
  o.kind = TfModelKind::FirstOrder;
  id.fit = fit_transfer_function(id.response, o);
  ASSERT_GT(id.fit.cost, 100.0);
  const auto ws = fit_quality_warnings(id, o, 0.2, 12.0);
  EXPECT_TRUE(mentions(ws, "unacceptable by CIFER's usual rule")) << ws.size();
  EXPECT_TRUE(mentions(ws, "above 100"));
}

TEST(FitQuality, PoorCoherenceAndAModeOutsideTheBandAreNamed) {
  Identification id;
  id.response = c172(0.99);
  for (std::size_t i = 0; i < id.response.coherence.size(); i += 3) id.response.coherence[i] = 0.99;
  for (std::size_t i = 0; i < id.response.coherence.size(); ++i)
    if (i % 3 != 0) id.response.coherence[i] = 0.3;
  id.fit = fit_transfer_function(id.response);
  id.fit.model.wn_radps = 246499.0;  // the reported Navion fit
  id.fit.model.zeta = 16231.0;
  const auto ws = fit_quality_warnings(id, {}, 0.2, 12.0);
  EXPECT_TRUE(mentions(ws, "coherence is poor: only 20 of 60")) << (ws.empty() ? "" : ws[0]);
  EXPECT_TRUE(mentions(ws, "wn = 2.465e+05 rad/s lies far outside"));
  EXPECT_TRUE(mentions(ws, "zeta = 1.623e+04"));
}

}  // namespace
}  // namespace pheagle::analysis
