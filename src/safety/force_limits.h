#pragma once
// The numbers the force safety stage enforces, per axis (pitch, roll, yaw).
// Defaults: the thesis's maximum forces (50 / 25 / 100 lbf), a rate limit
// that lets each axis go from its maximum to zero in 50 ms (1000 / 500 /
// 2000 lbf/s), ramp-out 60 ms (so a cause noticed at the next 100 Hz tick,
// on a loaded machine whose ticks come late, still has the force at zero
// within 100 ms of it: 80 ms was measured at 104 ms under load), ramp-in 1 s.
#include <string>

#include "safety/safe_forces.h"

namespace pheagle::safety {

inline constexpr double kMaxRampOutS = 0.100;  // issue 14: zero within 100 ms of any stop cause

struct ForceLimits {
  AxisValues max_force_lbf{50, 25, 100};
  AxisValues rate_limit_lbf_per_s{1000, 500, 2000};
  double ramp_out_s = 0.060;  // <= kMaxRampOutS
  double ramp_in_s = 1.0;
};

// "" when the limits are usable, else what is wrong, e.g. "rate_limit_lbf_per_s[0] = 100
// lbf/s cannot take 50 lbf to zero in ramp_out_s = 0.1 s: at least 500 lbf/s" (the
// ramp-out must never step faster than the rate limit).
std::string force_limits_problem(const ForceLimits& limits);

}  // namespace pheagle::safety
