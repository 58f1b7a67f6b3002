#include "control/lead_lag.h"

#include <algorithm>

#include "control/control_params.h"

namespace pheagle {

LeadLagBlock::LeadLagBlock(std::string name, double k, double t1_s, double t2_s,
                           std::vector<double> initial, const std::string& unit)
    : Block("lead_lag", std::move(name)), n_(static_cast<int>(initial.size())) {
  PHEAGLE_ASSERT(n_ >= 1);
  u_ = declare_input("u", n_, unit, true, "input");
  y_ = declare_output("y", n_, unit, true, "compensated input");
  for (int i = 0; i < n_; ++i)
    declare_continuous_state(element_name("x", i, n_), unit);
  k_ = declare_param("k", k, "", true, "gain");
  t1_ = declare_param("t1_s", t1_s, "s", true, "numerator (lead) time constant");
  t2_ = declare_param("t2_s", t2_s, "s", true, "denominator (lag) time constant (> 0)");
  initial_ = declare_param("initial", std::move(initial), unit, false, "low-passed input at start");
  derived_ = declare_cache(3);
}

void LeadLagBlock::prepare(double base_dt_s) { t2_floor_s_ = time_constant_floor(base_dt_s); }

void LeadLagBlock::on_params_changed(const BlockContext& c) const {
  double* t1 = c.param_data(t1_);
  double* t2 = c.param_data(t2_);
  *t1 = std::max(*t1, 0.0);
  *t2 = std::max(*t2, t2_floor_s_);
  double* d = c.cache(derived_);
  d[kInvT2] = 1.0 / *t2;
  d[kD] = c.param(k_) * *t1 * d[kInvT2];
  d[kC] = c.param(k_) - d[kD];
}

void LeadLagBlock::initialize(const BlockContext& c, double* x, double*) const {
  std::copy(c.params(initial_), c.params(initial_) + n_, x);
}

void LeadLagBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(u_);
  double* y = c.out(y_);
  const double* d = c.cache(derived_);
  for (int i = 0; i < n_; ++i) y[i] = d[kD] * u[i] + d[kC] * c.x()[i];
}

void LeadLagBlock::calc_derivatives(const BlockContext& c, double* xdot) const {
  const double* u = c.in(u_);
  const double inv_t2 = c.cache(derived_)[kInvT2];
  for (int i = 0; i < n_; ++i) xdot[i] = (u[i] - c.x()[i]) * inv_t2;
}

BlockType lead_lag_block_type() {
  return BlockType{
      "lead_lag", "control", "lead-lag compensator k (t1 s + 1)/(t2 s + 1)",
      "x' = (u - x)/t2;  y = k [(t1/t2) u + (1 - t1/t2) x]",
      "k = 1.0\nt1_s = 0.5\nt2_s = 0.1\n",
      [](const std::string& name, const Config& p, const LoadContext& load) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        const double k = p.number("k", 1.0);
        const double t1 = p.number("t1_s", "s");
        if (!(t1 >= 0)) p.fail("t1_s", "a time constant of zero or more", p.describe("t1_s"));
        const double t2 = read_time_constant(p, "t2_s", load.dt_s);
        return std::make_unique<LeadLagBlock>(
            name, k, t1, t2, read_broadcast(p, "initial", read_size(p), 0.0, unit), unit);
      }};
}

}  // namespace pheagle
