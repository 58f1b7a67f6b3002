#include "analysis/fit_quality.h"

#include <fmt/format.h>

namespace pheagle::analysis {

std::vector<std::string> fit_quality_warnings(const Identification& id, const FitOptions& o,
                                              double w_lo, double w_hi) {
  std::vector<std::string> out;
  const FitResult& f = id.fit;
  if (f.cost > kCiferAcceptableCost) {
    out.push_back(fmt::format(
        "fit cost J = {:.4g} is above 100: unacceptable by CIFER's usual rule (J <= 100 acceptable, "
        "J <= 50 hardly distinguishable from the data); the model does not describe this response. "
        "Try another --fit (second_zero for pitch rate), --fit-delay, or a smaller --amplitude",
        f.cost));
  }
  std::size_t in_band = 0, coherent = 0;
  const FrequencyResponse& r = id.response;
  for (std::size_t i = 0; i < r.freq_radps.size(); ++i) {
    if (r.freq_radps[i] < w_lo || r.freq_radps[i] > w_hi) continue;
    ++in_band;
    if (r.coherence[i] >= o.min_coherence) ++coherent;
  }
  // Half the band below the threshold: the fit rests on a fraction of the data.
  if (in_band > 0 && 2 * coherent < in_band) {
    out.push_back(fmt::format(
        "coherence is poor: only {} of {} frequency points in {:.3g}..{:.3g} rad/s have gamma^2 >= {:g}; "
        "the response there is noise or nonlinearity, not the system (a larger amplitude, a longer sweep, "
        "or a smaller band helps)",
        coherent, in_band, w_lo, w_hi, o.min_coherence));
  }
  const LowOrderTf& m = f.model;
  const bool has_wn = m.kind == TfModelKind::SecondOrder || m.kind == TfModelKind::SecondOrderZero;
  // A mode a decade past the band edges is extrapolation, not identification.
  if (has_wn && (m.wn_radps > 10.0 * f.band_hi_radps || m.wn_radps < 0.1 * f.band_lo_radps)) {
    out.push_back(fmt::format("fitted wn = {:.4g} rad/s lies far outside the fitted band {:.3g}..{:.3g} rad/s: "
                              "the data do not determine it",
                              m.wn_radps, f.band_lo_radps, f.band_hi_radps));
  }
  if (has_wn && m.zeta > 5.0) {
    out.push_back(fmt::format("fitted zeta = {:.4g}: two real poles, not a second-order mode; "
                              "try --fit first",
                              m.zeta));
  }
  return out;
}

}  // namespace pheagle::analysis
