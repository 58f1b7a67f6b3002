#include "fdm/actuator.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/input_error.h"
#include "sim/units.h"

namespace pheagle {

double actuator_clamp(const ActuatorParams& p, double pos) {
  // Not std::clamp: a live change may briefly give min > max; max wins then.
  if (pos < p.min) pos = p.min;
  if (pos > p.max) pos = p.max;
  return pos;
}

double actuator_rate(const ActuatorParams& p, double cmd, double pos) {
  double rate = (cmd - pos) / p.tau_s;
  if (rate > p.rate_max) rate = p.rate_max;
  if (rate < -p.rate_max) rate = -p.rate_max;
  if (pos >= p.max && rate > 0) rate = 0;
  if (pos <= p.min && rate < 0) rate = 0;
  return rate;
}

namespace {
// convert_units accepts any text as its own unit; a known unit converts to
// the base unit of one of the dimensions units.h knows.
bool known_unit(const std::string& unit) {
  for (const char* base : {"rad", "ft", "s", "ft/s", "rad/s", "lbf", "slug", "psf", "K", "g"})
    if (convert_units(1.0, unit, base)) return true;
  return false;
}

std::string rate_unit_of(const std::string& unit) {
  return unit.empty() || unit == "1" ? std::string() : unit + "/s";
}
}  // namespace

Actuator::Actuator(std::string name, ActuatorParams p, const std::string& unit)
    : Block("actuator", std::move(name)), p_(p) {
  PHEAGLE_ASSERT(p_.tau_s > 0 && p_.rate_max > 0 && p_.min <= p_.max);
  PHEAGLE_ASSERT(p_.x0 >= p_.min && p_.x0 <= p_.max);
  const std::string runit = rate_unit_of(unit);
  cmd_ = declare_input("cmd", 1, unit, true, "commanded position (only the rate output reads it directly)");
  pos_ = declare_output("pos", 1, unit, false, "actuator position, within [min, max]");
  rate_ = declare_output("rate", 1, runit, true, "actuator rate, within +-rate_max");
  declare_continuous_state("pos", unit);
  declare_param("tau_s", p_.tau_s, "s", false, "first-order time constant");
  min_ = declare_param("min", p_.min, unit, true, "lower position limit (within the travel at load)");
  max_ = declare_param("max", p_.max, unit, true, "upper position limit (within the travel at load)");
  rate_max_ = declare_param("rate_max", p_.rate_max, runit, true, "rate limit (magnitude)");
  declare_param("x0", p_.x0, unit, false, "initial position");
}

ActuatorParams Actuator::live(const BlockContext& c) const {
  ActuatorParams p = p_;
  p.min = c.param(min_);
  p.max = c.param(max_);
  p.rate_max = c.param(rate_max_);
  return p;
}

void Actuator::on_params_changed(const BlockContext& c) const {
  // project_state has no context, so it keeps the state within the travel
  // at load; a live limit beyond that travel could not be flown: clamp it.
  for (Param lim : {min_, max_}) {
    double* v = c.param_data(lim);
    *v = std::clamp(*v, p_.min, p_.max);
  }
}

void Actuator::initialize(const BlockContext&, double* x, double* xd) const {
  (void)xd;
  x[0] = p_.x0;
}

void Actuator::calc_state_outputs(const BlockContext& c) const {
  c.out(pos_)[0] = actuator_clamp(live(c), c.x()[0]);
}

void Actuator::calc_direct_outputs(const BlockContext& c) const {
  const ActuatorParams p = live(c);
  c.out(rate_)[0] = actuator_rate(p, c.in(cmd_)[0], actuator_clamp(p, c.x()[0]));
}

void Actuator::calc_derivatives(const BlockContext& c, double* xdot) const {
  xdot[0] = actuator_rate(live(c), c.in(cmd_)[0], c.x()[0]);
}

void Actuator::project_state(double* x) const { x[0] = actuator_clamp(p_, x[0]); }

namespace {

std::unique_ptr<Block> make_actuator(const std::string& name, const Config& params,
                                     const LoadContext&) {
  const std::string unit = params.string("unit", "rad");
  if (!unit.empty() && unit != "1" && !known_unit(unit))
    params.fail("unit", "a unit such as rad, deg, ft, or \"1\"", "\"" + unit + "\"");
  const std::string runit = rate_unit_of(unit);
  if (!runit.empty() && !known_unit(runit))
    params.fail("unit", "a unit whose rate (unit/s) is known, such as rad, deg, ft", "\"" + unit + "\"");
  const std::string u = unit == "1" ? "" : unit;

  ActuatorParams p;
  p.tau_s = params.number("tau", "s");
  if (!(p.tau_s > 0)) params.fail("tau", "a positive time constant (s)", params.describe("tau"));
  if (params.has("min")) p.min = params.number("min", u);
  if (params.has("max")) p.max = params.number("max", u);
  if (!(p.min < p.max))
    params.fail("max", "an upper limit above min (" + std::to_string(p.min) + " " + unit + ")",
                params.describe("max"));
  if (params.has("rate_max")) {
    p.rate_max = params.number("rate_max", runit);
    if (!(p.rate_max > 0))
      params.fail("rate_max", "a positive rate limit (" + (runit.empty() ? "per s" : runit) + ")",
                  params.describe("rate_max"));
  }
  p.x0 = params.number("x0", 0.0, u);
  if (p.x0 < p.min || p.x0 > p.max)
    params.fail("x0", "an initial position within [min, max]", params.describe("x0"));
  return std::make_unique<Actuator>(name, p, unit == "1" ? "1" : unit);
}

}  // namespace

BlockType actuator_block_type() {
  return BlockType{
      "actuator", "linear",
      "first-order actuator with rate and position limits",
      "rate = sat(|.| <= rate_max)((cmd - pos) / tau); zero outward at a position limit\n"
      "pos' = rate; pos clamped to [min, max] after every step (projection)",
      "unit = \"deg\"\n"
      "tau = \"0.05 s\"\n"
      "min = \"-25 deg\"\n"
      "max = \"25 deg\"\n"
      "rate_max = \"60 deg/s\"\n",
      make_actuator};
}

}  // namespace pheagle
