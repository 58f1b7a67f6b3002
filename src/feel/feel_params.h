#pragma once
// Reading a feel_axis table: the per-axis defaults (axis = "pitch" | "roll" |
// "yaw": the thesis's maximum forces), the thesis's MIL-STD-1797 feedback
// (thesis_feedback = true), a feedback written as a gradient with units
// ("8 lbf" per "1 g"), and gradients given per full travel or per inch.
#include "feel/feel_axis.h"
#include "sim/config.h"

namespace pheagle {

// The thesis's Table 1 for one axis: the fed-back state, its gradient and
// the maximum force (pitch Nz 8 lbf/g 50 lbf, roll p 1 lbf/(deg/s) 25 lbf,
// yaw beta 1 lbf/deg 100 lbf).
struct ThesisAxisFeel {
  const char* axis;
  const char* feedback_unit;      // unit of the signal wired to `feedback`
  double feedback_lbf_per_unit;   // in that unit
  double feedback_reference;      // the value that gives no force
  double max_force_lbf;
  double travel_in;               // a typical full deflection at the grip
};
// nullptr for an unknown axis name.
const ThesisAxisFeel* thesis_axis_feel(std::string_view axis);

FeelAxisParams read_feel_axis_params(const Config& p);

}  // namespace pheagle
