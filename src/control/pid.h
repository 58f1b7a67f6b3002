#pragma once
// pid: proportional-integral-derivative controller on an error signal, with
// a filtered derivative, output limits and back-calculation anti-windup.
//
// @system pid
//   input  u [1] feedthrough: the error e (reference minus measurement)
//   output y [1] direct: the limited command
// Continuous states:
//   i    the integral term (the integrator's output, in y's unit)
//   d_f  the derivative filter's state (e low-passed by tau_d_s)
// Equations:
//   D      = kd (e - d_f) / tau_d           (= kd s / (tau_d s + 1) applied to e)
//   v      = kp e + i + D                   (the unlimited command)
//   y      = min(max(v, y_min), y_max)
//   i'     = ki e + kb (y - v)              (back-calculation: bleeds i while limited)
//   d_f'   = (e - d_f) / tau_d
// Parameters (all tunable):
//   kp, ki (1/s), kd (s): gains; defaults kp = 1, ki = 0, kd = 0.
//   tau_d_s: derivative filter time constant, required when kd != 0, at
//            least dt/2 (default max(0.01 s, dt)); clamped live to dt/2, the
//            explicit solvers' stability bound for the filter pole.
//   y_min, y_max: output limits, default -/+ infinity (unit-aware with `unit`).
//   kb (1/s): anti-windup tracking gain, default ki/kp when kp > 0, else 1;
//             0 turns anti-windup off. Larger kb pulls the integral back faster.
//   initial_i: the integral's start value (e.g. a trim command), default 0.
//   unit (text): the unit of y (the error's unit is not checked); not written,
//   the unit y_min, y_max or initial_i are written in implies ("-25 deg": rad).
//
// Why back-calculation (Astrom & Hagglund, "Advanced PID Control", 3.5): it
// is continuous (no switching in the derivative, so the solver sees a smooth
// right-hand side), it recovers from saturation with a known time constant
// 1/kb, and it behaves exactly like the linear PID whenever y is inside its
// limits. The derivative acts on the error; put a gain on the measurement
// path if derivative kick on reference steps matters.
#include <limits>
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct PidGains {
  double kp = 1, ki = 0, kd = 0;
  double tau_d_s = 0.01;
  double y_min = -std::numeric_limits<double>::infinity();
  double y_max = std::numeric_limits<double>::infinity();
  double kb = 0;
  double initial_i = 0;
};

class PidBlock final : public Block {
 public:
  PidBlock(std::string name, const PidGains& gains, const std::string& unit);
  void prepare(double base_dt_s) override;
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void on_params_changed(const BlockContext& c) const override;

 private:
  InputPort u_;
  OutputPort y_;
  Param kp_, ki_, kd_, tau_d_, y_min_, y_max_, kb_, initial_i_;
  double tau_floor_s_ = 0;
  // 1/tau_d (derived), then e, v, y from calc_direct_outputs for
  // calc_derivatives (same state and time).
  CacheSlot cache_;
  enum { kInvTau, kE, kV, kY };
  enum State { kI, kDf };  // continuous states: the integral, the derivative filter
};

BlockType pid_block_type();

}  // namespace pheagle
