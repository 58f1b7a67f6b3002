#pragma once
// low_pass: first-order lag k / (tau s + 1), or second order
// k wn^2 / (s^2 + 2 zeta wn s + wn^2) when wn_radps is given. The output is
// a state, so the block is NOT feedthrough (it breaks algebraic loops, and
// it is the first-order plant of the control tests).
//
// @system low_pass
//   input  u [n, unit] (not feedthrough)
//   output y [n, unit] state output
// First order, per element: state x;  x' = (k u - x) / tau;  y = x.
// Second order, per element: states x, x_dot;
//   x'' = wn^2 (k u - x) - 2 zeta wn x';  y = x.
// Parameters (tunable):
//   tau_s (first order, at least dt/2, also when changed live) or wn_radps (> 0, "2 Hz" works) and zeta (>= 0, default 0.7).
//   k: DC gain, default 1.   initial: y at start (one or n values), default 0.
//   size: n, default 1.   unit (text).
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class LowPassBlock final : public Block {
 public:
  // First order.
  LowPassBlock(std::string name, double k, double tau_s, std::vector<double> initial,
               const std::string& unit);
  // Second order.
  LowPassBlock(std::string name, double k, double wn_radps, double zeta,
               std::vector<double> initial, const std::string& unit);
  void prepare(double base_dt_s) override;
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_state_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void on_params_changed(const BlockContext& c) const override;

  bool second_order() const { return second_; }

 private:
  void declare_common(const std::string& unit, double k, std::vector<double> initial);
  int n_;
  bool second_;
  InputPort u_;
  OutputPort y_;
  Param k_, tau_, wn_, zeta_, initial_;  // tau_ first order; wn_, zeta_ second
  CacheSlot derived_;
  enum { kInvTau, kWn2, kTwoZetaWn };
  double tau_floor_s_ = 1e-9;  // half the base step once prepared
};

BlockType low_pass_block_type();

}  // namespace pheagle
