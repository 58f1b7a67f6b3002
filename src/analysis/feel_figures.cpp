#include "analysis/feel_figures.h"

#include <algorithm>
#include <cmath>

#include "sim/units.h"

namespace pheagle::analysis {

ControlSensitivity control_sensitivity(const SadData& s, double g_fps2) {
  ControlSensitivity r;
  const double v = s.u1_fps, qbar = 0.5 * s.density_slugft3 * v * v;
  const double cw = s.weight_lbf / (qbar * s.wing_area_ft2);
  const double k = g_fps2 * s.chord_ft / (2.0 * v * v);
  const double rhs_l = cw - s.clq_hat * k, rhs_m = -s.cmq_hat * k;
  const double det = s.cla_per_rad * s.cmde_per_rad - s.cma_per_rad * s.clde_per_rad;
  r.elevator_per_g_rad = (s.cla_per_rad * rhs_m - s.cma_per_rad * rhs_l) / det;
  r.n_per_alpha_g_per_rad = qbar * s.wing_area_ft2 * s.cla_per_rad / s.weight_lbf;
  r.aileron_per_roll_rate_s = -s.clp_hat * s.span_ft / (2.0 * v) / s.clda_per_rad;
  r.rudder_per_sideslip = -s.cnbeta_per_rad / s.cndr_per_rad;
  return r;
}

void pitch_force_per_g_limits(double na, double nl, int level, double& min, double& max) {
  switch (level) {
    case 1:
      max = std::max(std::min(240.0 / na, 28.0), 56.0 / (nl - 1.0));
      min = std::max(21.0 / na, 3.0);
      break;
    case 2:
      max = std::max(std::min(360.0 / na, 42.5), 85.0 / (nl - 1.0));
      min = std::max(18.0 / na, 3.0);
      break;
    default:
      max = 56.0;
      min = std::max(12.0 / na, 3.0);
  }
}

namespace {

bool light_class(AircraftClass c) {
  return c == AircraftClass::I || c == AircraftClass::II_C || c == AircraftClass::IV;
}

Limit breakout_limit(const FeelAxisSetting& s, AircraftClass cls) {
  Limit l{"breakout", "lbf", s.breakout_lbf, 0.5, 3.0, "MIL-F-8785C 3.5.2.1, Table IX", false};
  const bool light = light_class(cls);
  if (s.axis == "pitch") l.max = light ? 3.0 : 5.0;
  if (s.axis == "roll") l.max = light ? 2.0 : 4.0;
  if (s.axis == "yaw") {
    l.min = 1.0;
    l.max = light ? 7.0 : 14.0;
  }
  return l;
}

}  // namespace

FeelFigures feel_figures(const FeelAxisSetting& s, const ControlSensitivity& a, AircraftClass cls,
                         double n_limit) {
  FeelFigures f{s.block, s.axis, 0, {}};
  const double k = s.spring_lbf_per_travel;
  const double inf = std::numeric_limits<double>::infinity();
  f.figures.push_back(Limit{"spring gradient", "lbf/in", k / s.travel_in, -inf, inf, "(no limit)", true});
  f.figures.push_back(breakout_limit(s, cls));
  if (s.axis == "pitch") {
    // Aft stick (+) is negative elevator: travel per g = (elevator per g) / gearing.
    f.travel_per_unit = a.elevator_per_g_rad / s.gearing_rad_per_travel;
    Limit l{"stick force per g", "lbf/g", s.feedback_lbf_per_unit + k * f.travel_per_unit, 0, 0,
            "MIL-F-8785C 3.2.2.2.1, Table V (Level 1)", false};
    pitch_force_per_g_limits(a.n_per_alpha_g_per_rad, n_limit, 1, l.min, l.max);
    f.figures.push_back(l);
  } else if (s.axis == "roll") {
    f.travel_per_unit = a.aileron_per_roll_rate_s / s.gearing_rad_per_travel;
    f.figures.push_back(Limit{"stick force per roll rate", "lbf/(deg/s)",
                              (s.feedback_lbf_per_unit + k * f.travel_per_unit) * kRadPerDeg, -inf, inf,
                              "(no number in MIL-F-8785C; 1797A 4.5.8.4 rates roll sensitivity)", false});
  } else if (s.axis == "yaw") {
    // Right pedal (+) gives negative beta: the force to hold per degree of
    // left sideslip (beta > 0) is the right-pedal force 3.3.6.1 asks for.
    f.travel_per_unit = a.rudder_per_sideslip / s.gearing_rad_per_travel;
    f.figures.push_back(Limit{"pedal force per deg of sideslip", "lbf/deg",
                              (s.feedback_lbf_per_unit + k * f.travel_per_unit) * kRadPerDeg, -inf, 0.0,
                              "MIL-F-8785C 3.3.6.1 (sign: right pedal for left sideslip)", false});
  }
  f.figures.push_back(Limit{"maximum force", "lbf", s.max_force_lbf, -inf, inf,
                            "the thesis, Table 1 (MIL-STD-1797 basics)", true});
  return f;
}

FeelCurve feel_curve(const FeelAxisSetting& s, int points) {
  FeelCurve c;
  for (int i = 0; i < points; ++i) {
    const double dx = -1.0 + 2.0 * i / (points - 1);
    const double f = s.breakout_lbf * std::clamp(dx / s.breakout_width, -1.0, 1.0) + s.spring_lbf_per_travel * dx;
    c.deflection_in.push_back(dx * s.travel_in);
    c.force_lbf.push_back(std::clamp(f, -s.max_force_lbf, s.max_force_lbf));
  }
  return c;
}

}  // namespace pheagle::analysis
