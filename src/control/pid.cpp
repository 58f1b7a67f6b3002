#include "control/pid.h"

#include <algorithm>

#include "control/control_params.h"

namespace pheagle {

PidBlock::PidBlock(std::string name, const PidGains& g, const std::string& unit)
    : Block("pid", std::move(name)) {
  u_ = declare_input("u", 1, "", true, "error e = reference - measurement");
  y_ = declare_output("y", 1, unit, true, "command, limited to [y_min, y_max]");
  declare_continuous_state("i", unit);
  declare_continuous_state("d_f", "");
  kp_ = declare_param("kp", g.kp, "", true, "proportional gain");
  ki_ = declare_param("ki", g.ki, "", true, "integral gain, 1/s");
  kd_ = declare_param("kd", g.kd, "", true, "derivative gain, s");
  tau_d_ = declare_param("tau_d_s", g.tau_d_s, "s", true, "derivative filter time constant");
  y_min_ = declare_param("y_min", g.y_min, unit, true, "lower output limit");
  y_max_ = declare_param("y_max", g.y_max, unit, true, "upper output limit");
  kb_ = declare_param("kb", g.kb, "", true, "anti-windup back-calculation gain, 1/s (0 = off)");
  initial_i_ = declare_param("initial_i", g.initial_i, unit, false, "integral term at start");
  cache_ = declare_cache(4);
}

void PidBlock::prepare(double base_dt_s) { tau_floor_s_ = time_constant_floor(base_dt_s); }

void PidBlock::on_params_changed(const BlockContext& c) const {
  double* tau = c.param_data(tau_d_);
  *tau = std::max(*tau, tau_floor_s_);
  c.cache(cache_)[kInvTau] = 1.0 / *tau;
}

void PidBlock::initialize(const BlockContext& c, double* x, double*) const {
  x[kI] = c.param(initial_i_);
  x[kDf] = 0.0;
}

void PidBlock::calc_direct_outputs(const BlockContext& c) const {
  double* k = c.cache(cache_);
  const double e = c.in(u_)[0];
  const double d = c.param(kd_) * (e - c.x()[kDf]) * k[kInvTau];
  const double v = c.param(kp_) * e + c.x()[kI] + d;
  const double y = std::min(std::max(v, c.param(y_min_)), c.param(y_max_));
  k[kE] = e;
  k[kV] = v;
  k[kY] = y;
  c.out(y_)[0] = y;
}

void PidBlock::calc_derivatives(const BlockContext& c, double* xdot) const {
  const double* k = c.cache(cache_);
  xdot[kI] = c.param(ki_) * k[kE] + c.param(kb_) * (k[kY] - k[kV]);
  xdot[kDf] = (k[kE] - c.x()[kDf]) * k[kInvTau];
}

BlockType pid_block_type() {
  return BlockType{
      "pid", "control", "PID on the error with filtered derivative and anti-windup",
      "D = kd (e - d_f)/tau_d; v = kp e + i + D; y = clamp(v, y_min, y_max);\n"
      "i' = ki e + kb (y - v); d_f' = (e - d_f)/tau_d",
      "kp = 2.0\nki = 0.5\nkd = 0.1\ntau_d_s = 0.05\ny_min = \"-25 deg\"\ny_max = \"25 deg\"\n"
      "unit = \"rad\"\n",
      [](const std::string& name, const Config& p, const LoadContext& load) -> std::unique_ptr<Block> {
        // y_min = "-25 deg" with no `unit` makes the pid speak rad.
        const std::string unit = read_unit_or_implied(p, {"y_min", "y_max", "initial_i"});
        PidGains g;
        g.kp = p.number("kp", 1.0);
        g.ki = p.number("ki", 0.0);
        g.kd = p.number("kd", 0.0);
        if (g.kd != 0.0 && !p.has("tau_d_s"))
          p.fail("tau_d_s", "a derivative filter time constant when kd is not 0", "nothing");
        g.tau_d_s = read_time_constant(p, "tau_d_s", std::max(0.01, load.dt_s), load.dt_s);
        g.y_min = p.number("y_min", g.y_min, unit);
        g.y_max = p.number("y_max", g.y_max, unit);
        if (!(g.y_min < g.y_max))
          p.fail("y_max", "an upper limit above y_min (" + p.describe("y_min") + ")",
                 p.describe("y_max"));
        g.kb = p.number("kb", g.kp > 0 ? g.ki / g.kp : 1.0);
        if (!(g.kb >= 0)) p.fail("kb", "an anti-windup gain of zero or more", p.describe("kb"));
        g.initial_i = p.number("initial_i", 0.0, unit);
        return std::make_unique<PidBlock>(name, g, unit);
      }};
}

}  // namespace pheagle
