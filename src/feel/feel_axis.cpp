#include "feel/feel_axis.h"

#include <algorithm>
#include <cmath>

#include "feel/feel_params.h"

namespace pheagle {

FeelAxisBlock::FeelAxisBlock(std::string name, const FeelAxisParams& p)
    : Block("feel_axis", std::move(name)), has_feedback_(!p.feedback_unit.empty()) {
  position_ = declare_input("position", 1, "1", true, "stick deflection, -1..1 of full travel");
  rate_ = declare_input("rate_1ps", 1, "", true, "stick velocity, full travels per second", true);
  // A feedback that is set must be wired (an unwired one would read 0 and
  // push with gradient x reference); without one the port is optional.
  feedback_ = declare_input("feedback", 1, has_feedback_ ? p.feedback_unit : "", true,
                            "the fed-back signal (Nz, p, beta, ...)", !has_feedback_);
  qbar_ = declare_input("qbar_psf", 1, "psf", true, "dynamic pressure, for qbar_ref_psf > 0", true);
  trim_position_ = declare_input("trim_position", 1, "1", true, "trim position channel", true);
  trim_beep_ = declare_input("trim_beep", 1, "1", false, "beep trim switch -1 / 0 / +1", true);
  cue_ = declare_input("cue_lbf", 1, "lbf", true, "cueing force (shaker, pusher)", true);
  force_ = declare_output("force_lbf", 1, "lbf", true, "commanded stick force, + toward + deflection");
  force_cmd_ = declare_output("force_cmd", 1, "1", true, "force_lbf / max_force_lbf: the D/A command");
  x0_ = declare_output("zero_force_position", 1, "1", true, "trimmed zero-force position");
  declare_discrete_state("beep_trim", "1");
  declare_continuous_state("rate_filtered_1ps", "");
  breakout_ = declare_param("breakout_lbf", p.breakout_lbf, "lbf", true, "breakout force");
  breakout_width_ = declare_param("breakout_width", p.breakout_width, "1", true,
                                  "deflection over which the breakout builds up (> 0)");
  spring_ = declare_param("spring_lbf_per_travel", p.spring_lbf_per_travel, "", true,
                          "spring gradient, lbf per full deflection from trim");
  damping_ = declare_param("damping_lbf_s_per_travel", p.damping_lbf_s_per_travel, "", true,
                           "damping, lbf per full travel per second");
  inertia_ = declare_param("inertia_lbf_s2_per_travel", p.inertia_lbf_s2_per_travel, "", true,
                           "added inertia, lbf per full travel per s^2");
  accel_filter_ = declare_param("accel_filter_s", p.accel_filter_s, "s", true,
                                "time constant of the acceleration estimate (>= dt/2)");
  feedback_gain_ = declare_param("feedback_lbf_per_unit", p.feedback_lbf_per_unit, "", true,
                                 "feedback gradient, lbf per unit of the feedback signal");
  feedback_ref_ = declare_param("feedback_reference", p.feedback_reference, p.feedback_unit, true,
                                "feedback value that gives no force (Nz: 1 g)");
  qbar_ref_ = declare_param("qbar_ref_psf", p.qbar_ref_psf, "psf", true,
                            "dynamic pressure at which the spring is as set (0: no scaling)");
  trim_rate_ = declare_param("trim_rate_1ps", p.trim_rate_1ps, "", true,
                             "beep trim rate, full travels per second");
  trim_offset_ = declare_param("trim_offset", p.trim_offset, "1", true, "fixed trim position");
  max_force_ = declare_param("max_force_lbf", p.max_force_lbf, "lbf", true, "force limit (> 0)");
  travel_ = declare_param("travel_in", p.travel_in, "", false,
                          "full deflection at the grip, in (for lbf/in in reports)");
}

// Live changes may not make the limit, the breakout ramp or the filter
// degenerate (a hook may not reject): clamp to the smallest sound values.
void FeelAxisBlock::on_params_changed(const BlockContext& c) const {
  double* fmax = c.param_data(max_force_);
  *fmax = std::max(std::abs(*fmax), 1e-9);
  double* w = c.param_data(breakout_width_);
  *w = std::max(std::abs(*w), 1e-9);
  double* tau = c.param_data(accel_filter_);
  *tau = std::max(*tau, 0.5 * h_s_);
}

double FeelAxisBlock::zero_force_position(const BlockContext& c) const {
  const double x0 = c.param(trim_offset_) + c.in(trim_position_)[0] + c.xd()[0];
  return std::clamp(x0, -1.0, 1.0);
}

void FeelAxisBlock::calc_direct_outputs(const BlockContext& c) const {
  const double x0 = zero_force_position(c);
  c.out(x0_)[0] = x0;
  const double dx = c.in(position_)[0] - x0;
  const double rate = c.in(rate_)[0];
  const double qref = c.param(qbar_ref_);
  const double s_q = qref > 0 ? c.in(qbar_)[0] / qref : 1.0;
  const double accel = (rate - c.x()[0]) / c.param(accel_filter_);
  const double f = -c.param(breakout_) * std::clamp(dx / c.param(breakout_width_), -1.0, 1.0) -
                   c.param(spring_) * s_q * dx - c.param(damping_) * rate -
                   c.param(inertia_) * accel -
                   c.param(feedback_gain_) * (c.in(feedback_)[0] - c.param(feedback_ref_)) +
                   c.in(cue_)[0];
  const double fmax = c.param(max_force_);
  const double limited = std::clamp(f, -fmax, fmax);
  c.out(force_)[0] = limited;
  c.out(force_cmd_)[0] = limited / fmax;
}

void FeelAxisBlock::calc_derivatives(const BlockContext& c, double* xdot) const {
  xdot[0] = (c.in(rate_)[0] - c.x()[0]) / c.param(accel_filter_);
}

void FeelAxisBlock::calc_update(const BlockContext& c, double* xd_next) const {
  const double beep = std::clamp(c.in(trim_beep_)[0], -1.0, 1.0);
  xd_next[0] = std::clamp(c.xd()[0] + beep * c.param(trim_rate_) * h_s_, -1.0, 1.0);
}

BlockType feel_axis_block_type() {
  return BlockType{
      "feel_axis", "feel",
      "artificial feel of one axis: breakout, spring, damping, inertia, state feedback, limit, trim",
      "x0 = clamp(trim_offset + trim_position + beep_trim, -1, 1); dx = position - x0;\n"
      "beep_trim(n+1) = clamp(beep_trim + clamp(trim_beep, -1, 1) trim_rate_1ps h, -1, 1);\n"
      "F = - breakout_lbf clamp(dx / breakout_width, -1, 1) - spring_lbf_per_travel s_q dx\n"
      "    - damping_lbf_s_per_travel rate - inertia_lbf_s2_per_travel (rate - r_f) / accel_filter_s\n"
      "    - feedback_lbf_per_unit (feedback - feedback_reference) + cue_lbf;\n"
      "r_f' = (rate - r_f) / accel_filter_s;  s_q = qbar_psf / qbar_ref_psf (1 if qbar_ref_psf = 0);\n"
      "force_lbf = clamp(F, -max_force_lbf, max_force_lbf); force_cmd = force_lbf / max_force_lbf.\n"
      "axis = \"pitch\" | \"roll\" | \"yaw\" sets max_force_lbf 50 / 25 / 100 and travel_in 4 / 3 / 3;\n"
      "thesis_feedback = true sets the thesis's MIL-STD-1797 feedback of the axis (pitch Nz\n"
      "8 lbf per g about 1 g; roll p 1 lbf per deg/s; yaw beta 1 lbf per deg, signed so that\n"
      "right pedal, which makes negative beta, is pushed back: feedback_lbf_per_unit = -57.3); otherwise\n"
      "feedback_unit (the wired signal's unit), feedback_lbf and feedback_per (\"8 lbf\" per \"1 g\")\n"
      "set it. Spring and damping may also be given per inch: spring_lbf_per_in, damping_lbf_s_per_in.\n"
      "Sources: the thesis pp. 13, 46, 53, 65 (Table 1); docs/feel.md.",
      "axis = \"pitch\"\nthesis_feedback = true\nbreakout_lbf = 1.0\nspring_lbf_per_in = 3.0\n"
      "damping_lbf_s_per_in = 0.2\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        return std::make_unique<FeelAxisBlock>(name, read_feel_axis_params(p));
      }};
}

}  // namespace pheagle
