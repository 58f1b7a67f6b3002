#include "control/washout.h"

#include <algorithm>

#include "control/control_params.h"

namespace pheagle {

WashoutBlock::WashoutBlock(std::string name, double tau_s, std::vector<double> initial,
                           const std::string& unit)
    : Block("washout", std::move(name)), n_(static_cast<int>(initial.size())) {
  PHEAGLE_ASSERT(n_ >= 1);
  u_ = declare_input("u", n_, unit, true, "input");
  y_ = declare_output("y", n_, unit, true, "high-passed input");
  for (int i = 0; i < n_; ++i)
    declare_continuous_state(element_name("x", i, n_), unit);
  tau_ = declare_param("tau_s", tau_s, "s", true, "time constant (> 0)");
  initial_ = declare_param("initial", std::move(initial), unit, false, "low-passed input at start");
  inv_tau_ = declare_cache(1);
}

void WashoutBlock::prepare(double base_dt_s) { tau_floor_s_ = time_constant_floor(base_dt_s); }

void WashoutBlock::on_params_changed(const BlockContext& c) const {
  double* tau = c.param_data(tau_);
  *tau = std::max(*tau, tau_floor_s_);
  c.cache(inv_tau_)[0] = 1.0 / *tau;
}

void WashoutBlock::initialize(const BlockContext& c, double* x, double*) const {
  std::copy(c.params(initial_), c.params(initial_) + n_, x);
}

void WashoutBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(u_);
  double* y = c.out(y_);
  for (int i = 0; i < n_; ++i) y[i] = u[i] - c.x()[i];
}

void WashoutBlock::calc_derivatives(const BlockContext& c, double* xdot) const {
  const double* u = c.in(u_);
  const double inv_tau = c.cache(inv_tau_)[0];
  for (int i = 0; i < n_; ++i) xdot[i] = (u[i] - c.x()[i]) * inv_tau;
}

BlockType washout_block_type() {
  return BlockType{
      "washout", "control", "high-pass (washout) tau s/(tau s + 1)",
      "x' = (u - x)/tau;  y = u - x", "tau_s = 1.0\n",
      [](const std::string& name, const Config& p, const LoadContext& load) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        const double tau = read_time_constant(p, "tau_s", load.dt_s);
        return std::make_unique<WashoutBlock>(
            name, tau, read_broadcast(p, "initial", read_size(p), 0.0, unit), unit);
      }};
}

}  // namespace pheagle
