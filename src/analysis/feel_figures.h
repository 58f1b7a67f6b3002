#pragma once
// The handling-quality figures of a feel system (`pheagle feel`): stick force
// per g in a steady pull-up, force per roll rate, force per degree of
// sideslip, breakout and gradients, each beside the MIL-F-8785C limit for the
// aircraft class, and the feel curve (force against deflection).
//
// The aircraft's part comes from its SAD (one trim point, linear):
//   steady pull-up at constant speed (Etkin & Reid 6.7; Nelson 2.6):
//     k = g c / (2 V^2)   (q-hat per g: q = g dn / V)
//     CLa da + CLde dde = CW dn - CLq k dn,   CW = W / (qbar S)
//     Cma da + Cmde dde = -Cmq k dn
//     -> dde/dn and da/dn by Cramer's rule;  n/alpha = qbar S CLa / W
//   steady roll, roll freedom only:  Clp (b / 2V) p + Clda da = 0
//   steady-heading sideslip, yaw balance only:  Cnbeta beta + Cndr dr = 0
// The feel's part: the pilot holds F = breakout + K dx + G s (s the fed-back
// signal), so per unit of the signal F/s = G + K (dx / ds), dx/ds = (surface
// per s) / (surface per travel, the gearing).
//
// Limits (MIL-F-8785C, 5 Nov 1980), center stick and pedals:
//   3.2.2.2.1 Table V   pitch force per g:  Level 1  max 240/(n/a), not more
//     than 28.0 nor less than 56/(nL - 1); min 21/(n/a), not less than 3.0;
//     Level 2  max 360/(n/a), <= 42.5, >= 85/(nL - 1); min 18/(n/a), >= 3.0;
//     Level 3  max 56.0; min 12/(n/a), >= 3.0  (lbf/g, n/a in g/rad)
//   3.5.2.1 Table IX    breakout (including friction): pitch stick 0.5-3.0
//     (Classes I, II-C, IV) / 0.5-5.0 (II-L, III); roll stick 0.5-2.0 /
//     0.5-4.0; pedals 1.0-7.0 / 1.0-14.0 lbf
//   3.3.6.1             pedal force in a steady sideslip: right pedal force
//     for left sideslip, increasing with it (a sign, no number)
// None of these numbers could be confirmed from the sources at hand (the
// stored copies of 8785C and 1797A show their front matter only): they are
// from the specification as remembered and are flagged `confirmed = false`.
#include <string>
#include <vector>

#include "analysis/handling_qualities.h"
#include "fdm/sad_file.h"

namespace pheagle::analysis {

struct ControlSensitivity {
  double elevator_per_g_rad = 0;          // steady pull-up, constant speed
  double n_per_alpha_g_per_rad = 0;
  double aileron_per_roll_rate_s = 0;     // rad of aileron per rad/s of p
  double rudder_per_sideslip = 0;         // rad of rudder per rad of beta
};
ControlSensitivity control_sensitivity(const SadData& sad, double g_fps2);

// One feel axis as the scenario sets it (feel_axis parameters) with the
// gearing measured on the diagram (surface rad per full travel).
struct FeelAxisSetting {
  std::string block;
  std::string axis;  // "pitch", "roll", "yaw": the surface it moves
  double breakout_lbf = 0;
  double breakout_width = 0.02;
  double spring_lbf_per_travel = 0;
  double travel_in = 4;
  double feedback_lbf_per_unit = 0;  // in the wired signal's unit (g, rad/s, rad)
  double max_force_lbf = 50;
  double gearing_rad_per_travel = 0;
};

struct Limit {
  std::string name;       // "stick force per g"
  std::string unit;       // "lbf/g"
  double value = 0;       // the feel's figure
  double min = 0, max = 0;  // Level 1 band
  std::string source;     // "MIL-F-8785C 3.2.2.2.1, Table V"
  bool confirmed = false; // the number seen in a source at hand
  bool within() const { return value >= min && value <= max; }
};

struct FeelFigures {
  std::string block, axis;
  double travel_per_unit = 0;  // full travels per g, per rad/s, per rad
  std::vector<Limit> figures;
};

// Level 1 limits of Table V (lbf/g) for n/alpha (g/rad) and the limit load factor nL.
void pitch_force_per_g_limits(double n_per_alpha, double n_limit, int level, double& min, double& max);

FeelFigures feel_figures(const FeelAxisSetting& s, const ControlSensitivity& a, AircraftClass cls,
                         double n_limit);

// The static feel curve, force the pilot holds against deflection (no
// feedback): F = breakout clamp(dx / width, -1, 1) + K dx, limited.
struct FeelCurve {
  std::vector<double> deflection_in, force_lbf;
};
FeelCurve feel_curve(const FeelAxisSetting& s, int points = 201);

}  // namespace pheagle::analysis
