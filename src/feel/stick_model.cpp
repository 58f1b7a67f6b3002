#include "feel/stick_model.h"

#include <algorithm>
#include <cmath>

namespace pheagle {

StickModelBlock::StickModelBlock(std::string name, const StickModelParams& p)
    : Block("stick_model", std::move(name)) {
  motor_ = declare_input("motor_force_lbf", 1, "lbf", false, "commanded motor force");
  pilot_ = declare_input("pilot_force_lbf", 1, "lbf", false, "the pilot's force on the grip", true);
  position_ = declare_output("position", 1, "1", false, "deflection, -1..1 of full travel");
  rate_ = declare_output("rate_1ps", 1, "", false, "velocity, full travels per second");
  declare_continuous_state("position", "1");
  declare_continuous_state("rate_1ps", "");
  mass_ = declare_param("mass_lbf_s2_per_travel", p.mass_lbf_s2_per_travel, "", true,
                        "grip mass, lbf per full travel per s^2 (> 0)");
  spring_ = declare_param("spring_lbf_per_travel", p.spring_lbf_per_travel, "", true,
                          "the mechanism's centring spring, lbf per full travel");
  damping_ = declare_param("damping_lbf_s_per_travel", p.damping_lbf_s_per_travel, "", true,
                           "the mechanism's damping, lbf per full travel per second");
  initial_ = declare_param("initial_position", p.initial_position, "1", false, "deflection at start");
}

void StickModelBlock::on_params_changed(const BlockContext& c) const {
  double* m = c.param_data(mass_);
  *m = std::max(std::abs(*m), 1e-6);
}

void StickModelBlock::initialize(const BlockContext& c, double* x, double*) const {
  x[kPosition] = c.param(initial_);
  x[kRate] = 0.0;
}

void StickModelBlock::calc_state_outputs(const BlockContext& c) const {
  c.out(position_)[0] = c.x()[kPosition];
  c.out(rate_)[0] = c.x()[kRate];
}

void StickModelBlock::calc_derivatives(const BlockContext& c, double* xdot) const {
  const double x = c.x()[kPosition], v = c.x()[kRate];
  const double f = c.in(motor_)[0] + c.in(pilot_)[0] - c.param(spring_) * x - c.param(damping_) * v;
  xdot[kPosition] = v;
  xdot[kRate] = f / c.param(mass_);
}

void StickModelBlock::project_state(double* x) const {
  if (x[kPosition] > 1.0) {
    x[kPosition] = 1.0;
    x[kRate] = std::min(x[kRate], 0.0);
  } else if (x[kPosition] < -1.0) {
    x[kPosition] = -1.0;
    x[kRate] = std::max(x[kRate], 0.0);
  }
}

BlockType stick_model_block_type() {
  return BlockType{
      "stick_model", "feel",
      "simulated stick: mass-spring-damper between stops, moved by motor and pilot forces",
      "position' = rate;  m rate' = motor_force_lbf + pilot_force_lbf - k position - c rate;\n"
      "m = mass_lbf_s2_per_travel, k = spring_lbf_per_travel, c = damping_lbf_s_per_travel;\n"
      "position held to [-1, 1], the rate into a stop zeroed.\n"
      "With a feel_axis of spring K and damping C: wn = sqrt((K + k)/m),\n"
      "zeta = (C + c) / (2 sqrt(m (K + k))), steady position = x0 + F_pilot / (K + k).\n"
      "Sources: the cab of the thesis (torque motors on stick and pedals); docs/feel.md.",
      "mass_lbf_s2_per_travel = 0.02\ndamping_lbf_s_per_travel = 0.1\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        StickModelParams s;
        s.mass_lbf_s2_per_travel = p.number("mass_lbf_s2_per_travel", s.mass_lbf_s2_per_travel);
        if (!(s.mass_lbf_s2_per_travel > 0))
          p.fail("mass_lbf_s2_per_travel", "a positive grip mass", p.describe("mass_lbf_s2_per_travel"));
        s.spring_lbf_per_travel = p.number("spring_lbf_per_travel", 0.0);
        s.damping_lbf_s_per_travel = p.number("damping_lbf_s_per_travel", 0.0);
        if (!(s.spring_lbf_per_travel >= 0) || !(s.damping_lbf_s_per_travel >= 0))
          p.fail(s.spring_lbf_per_travel >= 0 ? "damping_lbf_s_per_travel" : "spring_lbf_per_travel",
                 "a number of zero or more",
                 p.describe(s.spring_lbf_per_travel >= 0 ? "damping_lbf_s_per_travel" : "spring_lbf_per_travel"));
        s.initial_position = p.number("initial_position", 0.0);
        if (!(std::abs(s.initial_position) <= 1))
          p.fail("initial_position", "a deflection in -1..1", p.describe("initial_position"));
        return std::make_unique<StickModelBlock>(name, s);
      }};
}

}  // namespace pheagle
