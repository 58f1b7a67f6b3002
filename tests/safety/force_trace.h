#pragma once
// A force trace of the safety stage, and the three properties issue 14 asks
// of every trace: at zero within 100 ms of a stop cause, never a step larger
// than the rate limit allows, no force before the ramp-in.
#include <cmath>
#include <vector>

#include "safety/force_safety_stage.h"

namespace pheagle::safety::test {

struct TracePoint {
  double t_s;
  AxisValues f_lbf;
};

// The largest |f(k) - f(k-1)| / (R dt) over the trace: <= 1 keeps the rate limit.
inline double worst_rate_fraction(const std::vector<TracePoint>& tr, const ForceLimits& l) {
  double worst = 0;
  for (std::size_t k = 1; k < tr.size(); ++k) {
    const double dt = tr[k].t_s - tr[k - 1].t_s;
    for (std::size_t i = 0; i < 3; ++i)
      if (dt > 0) worst = std::max(worst, std::abs(tr[k].f_lbf[i] - tr[k - 1].f_lbf[i]) / (l.rate_limit_lbf_per_s[i] * dt));
  }
  return worst;
}

inline bool all_zero(const AxisValues& f) { return f[0] == 0 && f[1] == 0 && f[2] == 0; }

}  // namespace pheagle::safety::test
