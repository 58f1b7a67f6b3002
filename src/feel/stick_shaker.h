#pragma once
// stick_shaker: active stick cueing before the stall (the thesis p. 53: "a
// sine wave input with a frequency of about 5 hz would provide the input for
// a stick shaker"), and an optional stick pusher. Its cue_lbf goes to the
// pitch feel_axis's cue_lbf input, so the cue is limited with the rest of
// the feel force; shaker_on and pusher_on are outputs to record and chart.
//
// @system stick_shaker
//   input  alpha_rad        [1] rad  angle of attack
//   input  alpha_stall_rad  [1] rad  the model's stall angle (when stall_from_input = true)
//   output cue_lbf          [1] lbf  shaker sine plus pusher force (+ aft)
//   output shaker_on        [1] "1"  1 while alpha >= alpha_stall - onset_margin
//   output pusher_on        [1] "1"  1 while alpha >= alpha_stall - pusher_margin (pusher_lbf > 0)
//   output alpha_margin_rad [1] rad  alpha_stall - alpha
// Discrete state: phase_rad, the shaker's phase (0 at onset, so the force
// starts without a step).
// Equations (h = sample period):
//   on      = alpha >= alpha_stall - onset_margin_rad
//   phase(n+1) = on ? wrap(phase + 2 pi frequency_hz h) : 0
//   push    = pusher_lbf > 0 and alpha >= alpha_stall - pusher_margin_rad
//   cue_lbf = (on ? amplitude_lbf sin(phase) : 0) - (push ? pusher_lbf : 0)
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct StickShakerParams {
  bool stall_from_input = false;
  double alpha_stall_rad = 0.28;  // 16 deg when the model gives none
  double onset_margin_rad = 0.0524;  // 3 deg
  double amplitude_lbf = 5;
  double frequency_hz = 5;
  double pusher_lbf = 0;
  double pusher_margin_rad = 0.0175;  // 1 deg
};

class StickShakerBlock final : public Block {
 public:
  StickShakerBlock(std::string name, const StickShakerParams& p);
  void prepare(double base_dt_s) override { h_s_ = base_dt_s * update_every(); }
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;

 private:
  double stall_angle(const BlockContext& c) const;
  bool shaking(const BlockContext& c) const;

  InputPort alpha_, alpha_stall_;
  OutputPort cue_, shaker_on_, pusher_on_, margin_;
  Param alpha_stall_param_, onset_margin_, amplitude_, frequency_, pusher_, pusher_margin_;
  bool stall_from_input_ = false;
  double h_s_ = 0.01;
};

BlockType stick_shaker_block_type();

}  // namespace pheagle
