#include "control/low_pass.h"

#include <algorithm>
#include <cmath>

#include "control/control_params.h"

namespace pheagle {

LowPassBlock::LowPassBlock(std::string name, double k, double tau_s, std::vector<double> initial,
                           const std::string& unit)
    : Block("low_pass", std::move(name)), n_(static_cast<int>(initial.size())), second_(false) {
  declare_common(unit, k, std::move(initial));
  tau_ = declare_param("tau_s", tau_s, "s", true, "time constant (> 0)");
}

LowPassBlock::LowPassBlock(std::string name, double k, double wn_radps, double zeta,
                           std::vector<double> initial, const std::string& unit)
    : Block("low_pass", std::move(name)), n_(static_cast<int>(initial.size())), second_(true) {
  declare_common(unit, k, std::move(initial));
  wn_ = declare_param("wn_radps", wn_radps, "rad/s", true, "natural frequency (> 0)");
  zeta_ = declare_param("zeta", zeta, "", true, "damping ratio (>= 0)");
}

void LowPassBlock::declare_common(const std::string& unit, double k, std::vector<double> initial) {
  PHEAGLE_ASSERT(n_ >= 1);
  u_ = declare_input("u", n_, unit, false, "input");
  y_ = declare_output("y", n_, unit, false, "filtered input");
  for (int i = 0; i < n_; ++i) {
    declare_continuous_state(element_name("x", i, n_), unit);
    if (second_) declare_continuous_state(element_name("x_dot", i, n_), rate_unit_of(unit));
  }
  k_ = declare_param("k", k, "", true, "DC gain");
  initial_ = declare_param("initial", std::move(initial), unit, false, "output at start");
  derived_ = declare_cache(3);
}

void LowPassBlock::prepare(double base_dt_s) { tau_floor_s_ = time_constant_floor(base_dt_s); }

// Live values that would make the filter meaningless are pulled back to the
// nearest valid one (a hook cannot reject them).
void LowPassBlock::on_params_changed(const BlockContext& c) const {
  double* d = c.cache(derived_);
  if (!second_) {
    double* tau = c.param_data(tau_);
    *tau = std::max(*tau, tau_floor_s_);
    d[kInvTau] = 1.0 / *tau;
    return;
  }
  double* wn = c.param_data(wn_);
  double* zeta = c.param_data(zeta_);
  *wn = std::max(*wn, 1e-9);
  *zeta = std::max(*zeta, 0.0);
  d[kWn2] = *wn * *wn;
  d[kTwoZetaWn] = 2.0 * *zeta * *wn;
}

void LowPassBlock::initialize(const BlockContext& c, double* x, double*) const {
  const int per = second_ ? 2 : 1;
  const double* initial = c.params(initial_);
  for (int i = 0; i < n_; ++i) {
    x[per * i] = initial[i];
    if (second_) x[per * i + 1] = 0.0;
  }
}

void LowPassBlock::calc_state_outputs(const BlockContext& c) const {
  double* y = c.out(y_);
  const int per = second_ ? 2 : 1;
  for (int i = 0; i < n_; ++i) y[i] = c.x()[per * i];
}

void LowPassBlock::calc_derivatives(const BlockContext& c, double* xdot) const {
  const double* u = c.in(u_);
  const double* d = c.cache(derived_);
  const double k = c.param(k_);
  const double* xs = c.x();
  if (!second_) {
    for (int i = 0; i < n_; ++i) xdot[i] = (k * u[i] - xs[i]) * d[kInvTau];
    return;
  }
  for (int i = 0; i < n_; ++i) {
    const double x = xs[2 * i], v = xs[2 * i + 1];
    xdot[2 * i] = v;
    xdot[2 * i + 1] = d[kWn2] * (k * u[i] - x) - d[kTwoZetaWn] * v;
  }
}

BlockType low_pass_block_type() {
  return BlockType{
      "low_pass", "control", "first-order lag k/(tau s + 1) or second order (wn, zeta)",
      "first order: x' = (k u - x)/tau, y = x;\n"
      "second order: x'' = wn^2 (k u - x) - 2 zeta wn x', y = x",
      "tau_s = 0.5\nk = 1.0\n",
      [](const std::string& name, const Config& p, const LoadContext& load) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        const double k = p.number("k", 1.0);
        const int n = read_size(p);
        std::vector<double> initial = read_broadcast(p, "initial", n, 0.0, unit);
        if (p.has("wn_radps")) {
          if (p.has("tau_s"))
            p.fail("tau_s", "either tau_s (first order) or wn_radps (second order), not both",
                   p.describe("tau_s"));
          const double wn = read_positive(p, "wn_radps", "rad/s");
          const double zeta = p.number("zeta", 0.7);
          if (!(zeta >= 0)) p.fail("zeta", "a damping ratio of zero or more", p.describe("zeta"));
          return std::make_unique<LowPassBlock>(name, k, wn, zeta, std::move(initial), unit);
        }
        if (p.has("zeta")) p.fail("zeta", "wn_radps with it (zeta is for second order)", p.describe("zeta"));
        return std::make_unique<LowPassBlock>(name, k, read_time_constant(p, "tau_s", load.dt_s),
                                              std::move(initial), unit);
      }};
}

}  // namespace pheagle
