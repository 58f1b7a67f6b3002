#pragma once
// The stall: an optional nonlinear extension of the SAD's linear
// aerodynamics, read from a small TOML file beside the SAD (e.g.
// aircraft/navion_stall.toml). Past the joint angle alpha_j the static
// coefficients follow a table instead of the SAD's straight lines; below it
// the airplane is the plain SAD model bit for bit (every increment is 0).
//
// Alpha is the SAD's (measured from its trim point, CL1 at alpha = 0).
// With lin(alpha) the SAD's line (CL1 + CLa alpha, CD1 + CDa alpha,
// Cm1 + Cma alpha) and tab(alpha) the table, linear between points and held
// past the last one, whose first point is (alpha_j, lin(alpha_j)):
//   dC(alpha) = 0                        alpha <= alpha_j
//   dC(alpha) = tab(alpha) - lin(alpha)  alpha >  alpha_j      (C = CL, CD, Cm)
// so the coefficients are continuous at the joint by construction. The
// other SAD terms (u-hat, rates, controls, alphadot) still add on top.
// Post-stall roll-off (one wing lets go first):
//   dCl = roll_off_cl smoothstep((alpha - alpha_stall) / roll_off_ramp),
//   smoothstep(s) = 3 s^2 - 2 s^3 on [0, 1] (0 below, 1 above).
// Negative angles of attack stay linear (no table for them).
//
// File keys (all required except `note`; any other key is an error):
//   source = "..."  where the numbers come from
//   linear_to_alpha_deg    the joint alpha_j
//   alpha_deg = [...]      table breakpoints, increasing, all > alpha_j
//   cl, cd, cm = [...]     the static coefficients there (same length)
//   stall_alpha_deg        alpha at CLmax: the stall warning's angle; must
//                          be where the table (with the joint) has its largest CL
//   roll_off_cl, roll_off_ramp_deg (> 0)
#include <array>
#include <filesystem>

#include "fdm/sad_file.h"

namespace pheagle {

class Config;

inline constexpr int kMaxStallPoints = 24;

struct StallAero {
  bool enabled = false;
  int points = 0;  // with the joint as point 0
  std::array<double, kMaxStallPoints> alpha_rad{}, cl{}, cd{}, cm{};
  double stall_alpha_rad = 0;
  double roll_off_cl = 0;
  double roll_off_ramp_rad = 1;
  // The SAD's lines the increments are taken from.
  double cl1 = 0, cla_per_rad = 0, cd1 = 0, cda_per_rad = 0, cm1 = 0, cma_per_rad = 0;
};

struct StallIncrements {
  double cl = 0, cd = 0, cm = 0, roll = 0;
};

// No allocation, no throw; all zero for a disabled table or alpha <= alpha_j.
StallIncrements stall_increments(const StallAero& stall, double alpha_rad);

// Parses and checks the table (InputError with file:line:col on bad input).
StallAero parse_stall_aero(const Config& cfg, const SadData& sad);
StallAero load_stall_file(const std::filesystem::path& path, const SadData& sad);

}  // namespace pheagle
