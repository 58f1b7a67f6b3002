#include "feel/feel_params.h"

#include <cmath>

#include "sim/units.h"

namespace pheagle {

namespace {

// Travels are typical of a fighter's centre stick and pedals (the F-15 stick
// of the thesis's cab has about 4 in of aft travel); they only turn the
// per-travel gradients into the per-inch ones the specifications use.
// Signs: every feedback opposes the deflection that makes the signal. Aft
// stick raises Nz and right stick raises p, so those forces are -G (s - ref);
// right pedal yaws the nose right, which is negative sideslip (the wind
// from the left), so the pedal force is +1 lbf/deg times beta.
constexpr ThesisAxisFeel kThesisFeel[] = {
    {"pitch", "g", 8.0, 1.0, 50.0, 4.0},
    {"roll", "rad/s", 1.0 * kDegPerRad, 0.0, 25.0, 3.0},
    {"yaw", "rad", -1.0 * kDegPerRad, 0.0, 100.0, 3.0},
};

// A gradient given per full travel (KEY_per_travel) or per inch (KEY_per_in).
double read_gradient(const Config& p, const std::string& stem, double travel_in) {
  const std::string per_travel = stem + "_per_travel", per_in = stem + "_per_in";
  if (p.has(per_travel) && p.has(per_in))
    p.fail(per_in, "either " + per_travel + " or " + per_in + ", not both", p.describe(per_in));
  if (p.has(per_in)) return p.number(per_in) * travel_in;
  return p.number(per_travel, 0.0);
}

double read_nonnegative(const Config& p, const std::string& key, double fallback,
                        std::string_view unit = "") {
  const double v = p.number(key, fallback, unit);
  if (!(v >= 0) || !std::isfinite(v)) p.fail(key, "a number of zero or more", p.describe(key));
  return v;
}

}  // namespace

const ThesisAxisFeel* thesis_axis_feel(std::string_view axis) {
  for (const auto& a : kThesisFeel)
    if (axis == a.axis) return &a;
  return nullptr;
}

FeelAxisParams read_feel_axis_params(const Config& p) {
  FeelAxisParams f;
  const ThesisAxisFeel* axis = nullptr;
  if (p.has("axis")) {
    axis = thesis_axis_feel(p.string("axis"));
    if (!axis) p.fail("axis", "\"pitch\", \"roll\" or \"yaw\"", p.describe("axis"));
    f.max_force_lbf = axis->max_force_lbf;
    f.travel_in = axis->travel_in;
  }
  f.travel_in = p.number("travel_in", f.travel_in);
  if (!(f.travel_in > 0)) p.fail("travel_in", "a positive travel in inches", p.describe("travel_in"));
  f.max_force_lbf = p.number("max_force_lbf", f.max_force_lbf, "lbf");
  if (!(f.max_force_lbf > 0) || !std::isfinite(f.max_force_lbf))
    p.fail("max_force_lbf", "a positive force limit", p.describe("max_force_lbf"));
  f.breakout_lbf = read_nonnegative(p, "breakout_lbf", 0.0, "lbf");
  f.breakout_width = p.number("breakout_width", f.breakout_width);
  if (!(f.breakout_width > 0 && f.breakout_width <= 1))
    p.fail("breakout_width", "a deflection in (0, 1] of full travel", p.describe("breakout_width"));
  f.spring_lbf_per_travel = read_gradient(p, "spring_lbf", f.travel_in);
  f.damping_lbf_s_per_travel = read_gradient(p, "damping_lbf_s", f.travel_in);
  f.inertia_lbf_s2_per_travel = read_gradient(p, "inertia_lbf_s2", f.travel_in);
  f.accel_filter_s = p.number("accel_filter_s", f.accel_filter_s, "s");
  if (!(f.accel_filter_s > 0))
    p.fail("accel_filter_s", "a positive time constant", p.describe("accel_filter_s"));

  if (p.boolean("thesis_feedback", false)) {
    if (!axis) p.fail("thesis_feedback", "an axis (\"pitch\", \"roll\" or \"yaw\") to take it from", "no axis key");
    if (p.has("feedback_unit") || p.has("feedback_lbf"))
      p.fail("thesis_feedback", "either thesis_feedback or feedback_unit/feedback_lbf, not both", "both");
    f.feedback_unit = axis->feedback_unit;
    f.feedback_lbf_per_unit = axis->feedback_lbf_per_unit;
    f.feedback_reference = axis->feedback_reference;
  } else if (p.has("feedback_lbf")) {
    if (!p.has("feedback_unit"))
      p.fail("feedback_lbf", "a feedback_unit beside it, the unit of the signal wired to feedback (e.g. \"g\")",
             "no feedback_unit");
    f.feedback_unit = p.string("feedback_unit");
    if (!convert_units(1.0, f.feedback_unit, f.feedback_unit))
      p.fail("feedback_unit", "a unit (" + known_units() + ")", p.describe("feedback_unit"));
    const double per = p.number("feedback_per", 1.0, f.feedback_unit);
    if (!(per != 0) || !std::isfinite(per))
      p.fail("feedback_per", "a non-zero amount of the signal, e.g. \"1 deg/s\"", p.describe("feedback_per"));
    f.feedback_lbf_per_unit = p.number("feedback_lbf", "lbf") / per;
  }
  if (!f.feedback_unit.empty())
    f.feedback_reference = p.number("feedback_reference", f.feedback_reference, f.feedback_unit);
  else if (p.has("feedback_per") || p.has("feedback_reference") || p.has("feedback_unit"))
    p.fail("feedback_lbf", "a feedback gradient (feedback_lbf) for the other feedback keys", "nothing");

  f.qbar_ref_psf = read_nonnegative(p, "qbar_ref_psf", 0.0, "psf");
  f.trim_rate_1ps = read_nonnegative(p, "trim_rate_1ps", f.trim_rate_1ps);
  f.trim_offset = p.number("trim_offset", 0.0);
  if (!(std::abs(f.trim_offset) <= 1))
    p.fail("trim_offset", "a position in -1..1 of full travel", p.describe("trim_offset"));
  return f;
}

}  // namespace pheagle
