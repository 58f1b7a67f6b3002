#pragma once
// What a reader must be told about an identification before trusting it:
// CIFER's cost rule (J > 100 is unacceptable), too little coherence in the
// band, and fitted modes outside the band the data covers (a "wn 246499
// rad/s, zeta 16231" fit describes nothing). Empty when the fit is sound.
#include <string>
#include <vector>

#include "analysis/identification.h"

namespace pheagle::analysis {

// w_lo_radps..w_hi_radps: the band the input excited (the sweep's w0..w1).
std::vector<std::string> fit_quality_warnings(const Identification& id, const FitOptions& options,
                                              double w_lo_radps, double w_hi_radps);

}  // namespace pheagle::analysis
