#pragma once
// A first-order actuator (servo) with rate and position limits.
//
// @system actuator
//   Input:   cmd   (size 1, unit `unit`, feedthrough: only `rate` reads it)
//   Outputs: pos   (size 1, unit `unit`, state output)  actuator position
//            rate  (size 1, unit `unit`/s, direct)     actuator rate
//   State:   pos (continuous)
//   Params:  tau_s (time constant, s), min / max (position limits, `unit`,
//            tunable within the travel given at load: a live value outside
//            it is clamped to it), rate_max (rate limit, `unit`/s, tunable), x0.
//   Equations:
//     rate = sat_rate((cmd - pos) / tau)        |rate| <= rate_max
//     rate = 0 when pos >= max and rate > 0, or pos <= min and rate < 0
//     pos' = rate
//   How the limits live inside a fixed-step solver: the rate limit is a
//   saturation of the derivative, so every solver stage sees a bounded slope
//   and a rate-limited ramp is integrated exactly. The position limit is a
//   projection: after each step the state is clamped to [min, max] at load
//   (project_state, which sees no context), and while the state sits on a
//   limit (the live one) its derivative
//   pointing outward is zeroed, so a solver stage that overshoots sees no
//   further push and the output (also clamped) never leaves the limits. No
//   integrator windup: as soon as cmd comes back inside, the rate points
//   inward again.
//
// Scenario keys: unit ("rad", "deg", "ft", "1", ...; default "rad"), tau
// ("0.05 s"), min, max ("-25 deg"; default unlimited), rate_max ("60 deg/s";
// default unlimited), x0 (initial position, default 0, inside the limits).
#include <limits>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct ActuatorParams {
  double tau_s = 0.05;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  double rate_max = std::numeric_limits<double>::infinity();
  double x0 = 0;
};

// The limited rate for command `cmd` at position `pos` (the equations above);
// pure, for tests and for the block.
double actuator_rate(const ActuatorParams& p, double cmd, double pos);
// pos clamped to [min, max].
double actuator_clamp(const ActuatorParams& p, double pos);

class Actuator final : public Block {
 public:
  // `unit` is the position unit ("" for a generic signal); p must satisfy
  // tau_s > 0, min <= x0 <= max, rate_max > 0 (asserted; the factory checks).
  Actuator(std::string name, ActuatorParams p, const std::string& unit);

  // The parameters as loaded (the live limits are in each context).
  const ActuatorParams& params() const { return p_; }

  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_state_outputs(const BlockContext& c) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void project_state(double* x) const override;
  void on_params_changed(const BlockContext& c) const override;

 private:
  // The limits flown in this context, with the fixed tau_s and x0.
  ActuatorParams live(const BlockContext& c) const;

  ActuatorParams p_;  // at load: tau_s and x0 are fixed, min / max bound the travel
  InputPort cmd_;
  OutputPort pos_, rate_;
  Param min_, max_, rate_max_;
};

BlockType actuator_block_type();

}  // namespace pheagle
