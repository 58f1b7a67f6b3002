#include "fdm/propeller.h"

#include <algorithm>
#include <cmath>

namespace pheagle {

namespace {
constexpr double kSeaLevelDensity_slugft3 = 0.0023769;  // US 1976 at 0 ft
constexpr double kFtLbfPerSPerHp = 550.0;

// Power lapse and density ratio; sigma = 1 for an unconnected density (0).
void lapse_of(double density_slugft3, double* sigma, double* lapse) {
  if (!(density_slugft3 > 0)) {  // unconnected: the sea-level engine, exactly
    *sigma = *lapse = 1.0;
    return;
  }
  *sigma = density_slugft3 / kSeaLevelDensity_slugft3;
  *lapse = std::max(0.0, 1.132 * *sigma - 0.132);
}
}  // namespace

double propeller_thrust_lbf(const PropellerParams& p, double throttle, double vt_fps,
                            double density_slugft3) {
  double sigma = 1, lapse = 1;
  lapse_of(density_slugft3, &sigma, &lapse);
  const double power = kFtLbfPerSPerHp * p.power_hp * lapse;
  const double t0 = p.static_thrust_lbf * std::cbrt(lapse * lapse * sigma);
  const double t = std::clamp(throttle, 0.0, 1.0);
  // min(T0, eta P / V) without dividing by a small V.
  const double available = p.efficiency * power;
  const double full = (vt_fps > 0 && available < t0 * vt_fps) ? available / vt_fps : t0;
  return t * full;
}

PropellerBlock::PropellerBlock(std::string name, const PropellerParams& params)
    : Block("propeller", std::move(name)) {
  throttle_ = declare_input("throttle", 1, "1", true, "throttle, 0 idle .. 1 full");
  vt_ = declare_input("vt_fps", 1, "ft/s", true, "true airspeed");
  rho_ = declare_input("density_slugft3", 1, "slug/ft^3", true,
                       "air density (unconnected: sea level, no power lapse)", true);
  thrust_ = declare_output("thrust_lbf", 1, "lbf", true, "thrust");
  force_ = declare_output("force_body_lbf", 3, "lbf", true, "thrust along body x, through the cg");
  power_ = declare_output("power_hp", 1, "hp", true, "shaft power at this throttle and density");
  static_thrust_ = declare_param("static_thrust_lbf", params.static_thrust_lbf, "lbf", true,
                                 "full-throttle thrust at rest, sea level");
  power_hp_ = declare_param("power_hp", params.power_hp, "hp", true, "full-throttle shaft power, sea level");
  efficiency_ = declare_param("efficiency", params.efficiency, "1", true, "propulsive efficiency at speed");
}

void PropellerBlock::calc_direct_outputs(const BlockContext& c) const {
  const PropellerParams p{c.param(static_thrust_), c.param(power_hp_), c.param(efficiency_)};
  const double rho = c.in(rho_)[0];
  const double throttle = c.in(throttle_)[0];
  const double thrust = propeller_thrust_lbf(p, throttle, c.in(vt_)[0], rho);
  double sigma = 1, lapse = 1;
  lapse_of(rho, &sigma, &lapse);
  double* force = c.out(force_);
  c.out(thrust_)[0] = thrust;
  force[0] = thrust;
  force[1] = 0;
  force[2] = 0;
  c.out(power_)[0] = std::clamp(throttle, 0.0, 1.0) * p.power_hp * lapse;
}

namespace {

double checked(const Config& p, const char* key, const char* unit, double lo, double hi,
               const char* expected) {
  const double v = p.number(key, unit);
  if (!std::isfinite(v) || v < lo || v > hi) p.fail(key, expected, p.describe(key));
  return v;
}

}  // namespace

PropellerParams parse_propeller_params(const Config& p) {
  PropellerParams pp;
  pp.static_thrust_lbf = checked(p, "static_thrust_lbf", "lbf", 0, 1e6, "a static thrust from 0 to 1e6 lbf");
  pp.power_hp = checked(p, "power_hp", "", 0, 1e5, "a power from 0 to 100000 hp");
  pp.efficiency =
      p.has("efficiency") ? checked(p, "efficiency", "", 0, 1, "a propulsive efficiency from 0 to 1") : 0.8;
  return pp;
}

BlockType propeller_block_type() {
  return BlockType{
      "propeller", "flight model",
      "engine + propeller thrust: static thrust at rest, constant power (eta P / V) at speed",
      "sigma = rho / 0.0023769 (1 unconnected), lapse = max(0, 1.132 sigma - 0.132)\n"
      "P = 550 power_hp lapse, T0 = static_thrust_lbf lapse^(2/3) sigma^(1/3)\n"
      "T = throttle min(T0, efficiency P / V);  force_body_lbf = (T, 0, 0)",
      "static_thrust_lbf = 850\npower_hp = 205\nefficiency = 0.8\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        return std::make_unique<PropellerBlock>(name, parse_propeller_params(p));
      }};
}

}  // namespace pheagle
