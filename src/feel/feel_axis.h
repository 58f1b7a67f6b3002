#pragma once
// feel_axis: the artificial feel of one cab axis (pitch stick, roll stick or
// pedals), the force the torque motor is commanded to put on the stick. The
// thesis's feel system (pp. 13, 46, 53, 65): spring and damping from stick
// position and velocity, a feedback of any aircraft state with its gradient
// (MIL-STD-1797 basics: pitch from Nz at 8 lbf/g, roll from p at
// 1 lbf/(deg/s), yaw from beta at 1 lbf/deg), feel proportional to dynamic
// pressure, a maximum force per axis (50 / 25 / 100 lbf) and trim.
//
// @system feel_axis
//   input  position       [1] "1"   stick deflection, -1..1 of full travel (+ aft / right)
//   input  rate_1ps       [1] ""    stick velocity, full travels per second (optional)
//   input  feedback       [1] unit  the fed-back signal (required when a feedback is set)
//   input  qbar_psf       [1] psf   dynamic pressure (optional; used when qbar_ref_psf > 0)
//   input  trim_position  [1] "1"   a trim position channel (optional)
//   input  trim_beep      [1] "1"   beep trim switch, -1 / 0 / +1 (optional)
//   input  cue_lbf        [1] lbf   cueing force added before the limit (shaker, pusher)
//   output force_lbf      [1] lbf   commanded stick force, + pushes toward + deflection
//   output force_cmd      [1] "1"   force_lbf / max_force_lbf, the D/A force command -1..1
//   output zero_force_position [1] "1"  the trimmed zero-force position x0
// States: beep_trim (discrete, the beep trim's integral), rate_filtered
// (continuous, for the inertia term's acceleration estimate).
// Equations (dx = x - x0, every term opposes the pilot):
//   x0      = clamp(trim_offset + trim_position + beep_trim, -1, 1)
//   beep_trim(n+1) = clamp(beep_trim + clamp(trim_beep, -1, 1) trim_rate h, -1, 1)
//   F_b     = -breakout_lbf clamp(dx / breakout_width, -1, 1)
//   F_k     = -spring_lbf_per_travel s_q dx,   s_q = qbar / qbar_ref_psf (1 when qbar_ref_psf = 0)
//   F_c     = -damping_lbf_s_per_travel rate
//   F_m     = -inertia_lbf_s2_per_travel a,  a = (rate - r_f) / tau_a,  r_f' = a
//   F_fb    = -feedback_lbf_per_unit (feedback - feedback_reference)
//   force_lbf = clamp(F_b + F_k + F_c + F_m + F_fb + cue, -max_force_lbf, max_force_lbf)
// The breakout is a steep linear ramp over breakout_width rather than a
// sign function, so a simulated stick resting at x0 does not chatter; the
// pilot still needs the breakout force to move past it.
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct FeelAxisParams {
  double breakout_lbf = 0;
  double breakout_width = 0.02;
  double spring_lbf_per_travel = 0;
  double damping_lbf_s_per_travel = 0;
  double inertia_lbf_s2_per_travel = 0;
  double accel_filter_s = 0.02;
  std::string feedback_unit;  // "" = no feedback input
  double feedback_lbf_per_unit = 0;
  double feedback_reference = 0;
  double qbar_ref_psf = 0;
  double trim_rate_1ps = 0.2;
  double trim_offset = 0;
  double max_force_lbf = 50;
  double travel_in = 4;  // full deflection at the grip, for lbf/in in reports
};

class FeelAxisBlock final : public Block {
 public:
  FeelAxisBlock(std::string name, const FeelAxisParams& p);
  void prepare(double base_dt_s) override { h_s_ = base_dt_s * update_every(); }
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;
  void on_params_changed(const BlockContext& c) const override;

 private:
  double zero_force_position(const BlockContext& c) const;

  InputPort position_, rate_, feedback_, qbar_, trim_position_, trim_beep_, cue_;
  OutputPort force_, force_cmd_, x0_;
  Param breakout_, breakout_width_, spring_, damping_, inertia_, accel_filter_;
  Param feedback_gain_, feedback_ref_, qbar_ref_, trim_rate_, trim_offset_, max_force_, travel_;
  bool has_feedback_ = false;
  double h_s_ = 0.01;
};

BlockType feel_axis_block_type();

}  // namespace pheagle
