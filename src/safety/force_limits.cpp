#include "safety/force_limits.h"

#include <cmath>

#include <fmt/format.h>

namespace pheagle::safety {

std::string force_limits_problem(const ForceLimits& l) {
  if (!(l.ramp_out_s > 0 && l.ramp_out_s <= kMaxRampOutS))
    return fmt::format("ramp_out_s = {:g} s: expected > 0 and <= {:g} s", l.ramp_out_s, kMaxRampOutS);
  if (!(l.ramp_in_s > 0 && std::isfinite(l.ramp_in_s)))
    return fmt::format("ramp_in_s = {:g} s: expected > 0", l.ramp_in_s);
  for (std::size_t i = 0; i < l.max_force_lbf.size(); ++i) {
    const double f = l.max_force_lbf[i], r = l.rate_limit_lbf_per_s[i];
    if (!(f > 0 && std::isfinite(f))) return fmt::format("max_force_lbf[{}] = {:g} lbf: expected > 0", i, f);
    if (!(r > 0 && std::isfinite(r))) return fmt::format("rate_limit_lbf_per_s[{}] = {:g} lbf/s: expected > 0", i, r);
    // The ramp-out takes the largest force to zero in ramp_out_s; a lower
    // rate limit would make it break one promise or the other.
    if (r < f / l.ramp_out_s * (1 - 1e-12))
      return fmt::format("rate_limit_lbf_per_s[{}] = {:g} lbf/s cannot take {:g} lbf to zero in ramp_out_s = {:g} s: "
                         "expected at least {:g} lbf/s",
                         i, r, f, l.ramp_out_s, f / l.ramp_out_s);
  }
  return "";
}

}  // namespace pheagle::safety
