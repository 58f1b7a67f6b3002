#include "safety/force_safety.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "sim/wall_clock.h"

namespace pheagle::safety {

ForceSafety::ForceSafety(const ForceLimits& limits, double dt_s, bool wall_clock, double watchdog_timeout_s)
    : stage_(limits), outputs_(watchdog_timeout_s), dt_s_(dt_s), wall_clock_(wall_clock) {}

ForceSafety::~ForceSafety() {
  if (!stage_.output().is_zero()) ramp_to_zero(StopCause::exception);
}

double ForceSafety::next_dt_s() {
  if (!wall_clock_) return dt_s_;
  const std::int64_t now = monotonic_ns();
  // The first step of a flight (or after a watchdog trip) starts the clock:
  // no time has passed yet, so it writes zero and the ramp-in starts there.
  const double dt = last_ns_ == 0 ? 0.0 : static_cast<double>(now - last_ns_) * 1e-9;
  last_ns_ = now;
  return dt;
}

const SafeForces& ForceSafety::step(const AxisValues& command_lbf) {
  last_command_lbf_ = command_lbf;
  // The watchdog zeroed the outputs while the loop was away: start again
  // from zero with a ramp-in rather than stepping back to the old force.
  if (outputs_.take_watchdog_trip()) {
    stage_.restart_from_zero();
    last_ns_ = 0;  // and the ramp-in's clock: the hang is not ramp-in time
  }
  const SafeForces& out = stage_.step(command_lbf, next_dt_s());
  outputs_.write(out);
  return out;
}

void ForceSafety::ramp_to_zero(StopCause cause) {
  stage_.hold(cause);
  const int max_steps = static_cast<int>(std::ceil(stage_.limits().ramp_out_s / dt_s_)) + 1;
  for (int i = 0; i < max_steps; ++i) {
    if (step(last_command_lbf_).is_zero() && !stage_.ramping_out()) return;
    if (wall_clock_) std::this_thread::sleep_for(std::chrono::nanoseconds(static_cast<std::int64_t>(dt_s_ * 1e9)));
  }
}

}  // namespace pheagle::safety
