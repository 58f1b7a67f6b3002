#include "feel/stick_shaker.h"

#include <cmath>
#include <numbers>

namespace pheagle {

StickShakerBlock::StickShakerBlock(std::string name, const StickShakerParams& p)
    : Block("stick_shaker", std::move(name)), stall_from_input_(p.stall_from_input) {
  alpha_ = declare_input("alpha_rad", 1, "rad", true, "angle of attack");
  alpha_stall_ = declare_input("alpha_stall_rad", 1, "rad", true,
                               "the model's stall angle (read when stall_from_input = true)",
                               !p.stall_from_input);
  cue_ = declare_output("cue_lbf", 1, "lbf", true, "shaker sine plus pusher force");
  shaker_on_ = declare_output("shaker_on", 1, "1", true, "1 while the shaker runs");
  pusher_on_ = declare_output("pusher_on", 1, "1", true, "1 while the pusher pushes");
  margin_ = declare_output("alpha_margin_rad", 1, "rad", true, "alpha_stall - alpha");
  declare_discrete_state("phase_rad", "rad");
  alpha_stall_param_ = declare_param("alpha_stall_rad", p.alpha_stall_rad, "rad", true,
                                     "stall angle when stall_from_input is false");
  onset_margin_ = declare_param("onset_margin_rad", p.onset_margin_rad, "rad", true,
                                "the shaker starts this far below the stall angle");
  amplitude_ = declare_param("amplitude_lbf", p.amplitude_lbf, "lbf", true, "shaker force amplitude");
  frequency_ = declare_param("frequency_hz", p.frequency_hz, "Hz", true, "shaker frequency");
  pusher_ = declare_param("pusher_lbf", p.pusher_lbf, "lbf", true, "pusher force, nose down (0: no pusher)");
  pusher_margin_ = declare_param("pusher_margin_rad", p.pusher_margin_rad, "rad", true,
                                 "the pusher acts this far below the stall angle");
}

double StickShakerBlock::stall_angle(const BlockContext& c) const {
  return stall_from_input_ ? c.in(alpha_stall_)[0] : c.param(alpha_stall_param_);
}

bool StickShakerBlock::shaking(const BlockContext& c) const {
  return c.in(alpha_)[0] >= stall_angle(c) - c.param(onset_margin_);
}

void StickShakerBlock::calc_direct_outputs(const BlockContext& c) const {
  const double alpha = c.in(alpha_)[0], stall = stall_angle(c);
  const bool on = shaking(c);
  const bool push = c.param(pusher_) > 0 && alpha >= stall - c.param(pusher_margin_);
  c.out(shaker_on_)[0] = on ? 1.0 : 0.0;
  c.out(pusher_on_)[0] = push ? 1.0 : 0.0;
  c.out(margin_)[0] = stall - alpha;
  c.out(cue_)[0] = (on ? c.param(amplitude_) * std::sin(c.xd()[0]) : 0.0) -
                   (push ? c.param(pusher_) : 0.0);
}

void StickShakerBlock::calc_update(const BlockContext& c, double* xd_next) const {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  xd_next[0] = shaking(c) ? std::fmod(c.xd()[0] + two_pi * c.param(frequency_) * h_s_, two_pi) : 0.0;
}

BlockType stick_shaker_block_type() {
  return BlockType{
      "stick_shaker", "feel", "stall cue: a ~5 Hz stick shaker and an optional pusher, from the alpha margin",
      "on = alpha >= alpha_stall - onset_margin_rad;\n"
      "phase(n+1) = on ? (phase + 2 pi frequency_hz h) mod 2 pi : 0;\n"
      "push = pusher_lbf > 0 and alpha >= alpha_stall - pusher_margin_rad;\n"
      "cue_lbf = (on ? amplitude_lbf sin(phase) : 0) - (push ? pusher_lbf : 0).\n"
      "alpha_stall is the parameter alpha_stall_rad, or the alpha_stall_rad input when\n"
      "stall_from_input = true (a 6-DOF with a stall model gives it).\n"
      "Sources: the thesis p. 53 (a sine of about 5 Hz); docs/feel.md.",
      "alpha_stall_rad = \"15 deg\"\nonset_margin_rad = \"3 deg\"\namplitude_lbf = 5.0\n"
      "frequency_hz = 5.0\npusher_lbf = 20.0\npusher_margin_rad = \"0.5 deg\"\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        StickShakerParams s;
        s.stall_from_input = p.boolean("stall_from_input", false);
        if (s.stall_from_input && p.has("alpha_stall_rad"))
          p.fail("alpha_stall_rad", "no stall angle when stall_from_input = true (the input gives it)",
                 p.describe("alpha_stall_rad"));
        s.alpha_stall_rad = p.number("alpha_stall_rad", s.alpha_stall_rad, "rad");
        s.onset_margin_rad = p.number("onset_margin_rad", s.onset_margin_rad, "rad");
        if (!(s.onset_margin_rad >= 0))
          p.fail("onset_margin_rad", "a margin of zero or more", p.describe("onset_margin_rad"));
        s.amplitude_lbf = p.number("amplitude_lbf", s.amplitude_lbf, "lbf");
        if (!(s.amplitude_lbf >= 0))
          p.fail("amplitude_lbf", "an amplitude of zero or more", p.describe("amplitude_lbf"));
        s.frequency_hz = p.number("frequency_hz", s.frequency_hz, "Hz");
        if (!(s.frequency_hz > 0))
          p.fail("frequency_hz", "a positive frequency", p.describe("frequency_hz"));
        s.pusher_lbf = p.number("pusher_lbf", s.pusher_lbf, "lbf");
        if (!(s.pusher_lbf >= 0)) p.fail("pusher_lbf", "a force of zero or more", p.describe("pusher_lbf"));
        s.pusher_margin_rad = p.number("pusher_margin_rad", s.pusher_margin_rad, "rad");
        return std::make_unique<StickShakerBlock>(name, s);
      }};
}

}  // namespace pheagle
