#include "io/inceptor_block.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pheagle {

InceptorBlock::InceptorBlock(std::string type, std::string name, InceptorLimits limits)
    : Block(std::move(type), std::move(name)) {
  trim_elevator_ = declare_input("trim_elevator_rad", 1, "rad", true, "elevator the stick flies about (trim)", true);
  trim_aileron_ = declare_input("trim_aileron_rad", 1, "rad", true, "aileron the stick flies about (trim)", true);
  trim_rudder_ = declare_input("trim_rudder_rad", 1, "rad", true, "rudder the pedals fly about (trim)", true);
  trim_throttle_ = declare_input("trim_throttle", 1, "1", true, "throttle held until the lever moves (trim)", true);
  elevator_ = declare_output("elevator_rad", 1, "rad", true, "elevator, + trailing edge down (stick forward)");
  aileron_ = declare_output("aileron_rad", 1, "rad", true, "aileron, + rolls right (stick right)");
  rudder_ = declare_output("rudder_rad", 1, "rad", true, "rudder, + yaws the nose left (left pedal)");
  throttle_ = declare_output("throttle", 1, "1", true, "throttle, 0 idle .. 1 full");
  connected_ = declare_output("connected_flag", 1, "1", false, "1 while a device delivers samples, 0 while holding");
  stick_ = declare_output("stick", 3, "1", false, "normalized pitch (+ forward), roll (+ right), pedals (+ right)");
  seq_ = declare_output("sample_seq", 1, "1", false, "sequence number of the inceptor sample in use");
  sample_time_ = declare_output("sample_time_s", 1, "s", false, "monotonic time of that sample's device reading");
  brake_ = declare_output("brake", 1, "1", false, "wheel brakes, 0 off .. 1 full");
  set_meaning(connected_, OutputMeaning::inceptor_connected);
  set_meaning(stick_, OutputMeaning::inceptor_stick);
  set_meaning(sample_time_, OutputMeaning::input_sample_time_s);
  // Each surface reads only its own trim input.
  set_feedthrough(elevator_, {trim_elevator_});
  set_feedthrough(aileron_, {trim_aileron_});
  set_feedthrough(rudder_, {trim_rudder_});
  set_feedthrough(throttle_, {trim_throttle_});
  for (const char* s : {"stick_elevator", "stick_aileron", "stick_rudder", "lever", "lever_valid",
                        "elevator_trim", "connected", "sample_seq", "sample_time_s", "brake"})
    declare_discrete_state(s, "1");
  elevator_max_ = declare_param("elevator_max_rad", limits.elevator_max_rad, "rad", true, "elevator at full stick");
  aileron_max_ = declare_param("aileron_max_rad", limits.aileron_max_rad, "rad", true, "aileron at full stick");
  rudder_max_ = declare_param("rudder_max_rad", limits.rudder_max_rad, "rad", true, "rudder at full pedal");
  elevator_trim_max_ = declare_param("elevator_trim_max_rad", limits.elevator_trim_max_rad, "rad", true,
                                     "elevator at full trim");
  channel_ = declare_host_binding("inceptor");
}

void InceptorBlock::calc_state_outputs(const BlockContext& c) const {
  const double* xd = c.xd();
  *c.out(connected_) = xd[kConn];
  double* st = c.out(stick_);
  st[0] = xd[kSe];
  st[1] = xd[kSa];
  st[2] = xd[kSr];
  *c.out(seq_) = xd[kSeqState];
  *c.out(sample_time_) = xd[kTimeState];
  *c.out(brake_) = xd[kBrakeState];
}

void InceptorBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* xd = c.xd();
  *c.out(elevator_) = *c.in(trim_elevator_) + c.param(elevator_max_) * xd[kSe] +
                      c.param(elevator_trim_max_) * xd[kTe];
  *c.out(aileron_) = *c.in(trim_aileron_) + c.param(aileron_max_) * xd[kSa];
  *c.out(rudder_) = *c.in(trim_rudder_) - c.param(rudder_max_) * xd[kSr];
  *c.out(throttle_) = xd[kLeverValid] != 0 ? xd[kLever] : *c.in(trim_throttle_);
}

void InceptorBlock::calc_update(const BlockContext& c, double* xd_next) const {
  const double* xd = c.xd();
  // Bound by the flight session for this run (null: nothing flies the stick).
  InceptorChannel* channel = c.host<InceptorChannel>(channel_);
  if (channel == nullptr) {
    for (int i = 0; i < kNumStates; ++i) xd_next[i] = xd[i];
    xd_next[kConn] = 0;
    return;
  }
  const InceptorSample& s = channel->read();
  const bool finite = std::isfinite(s.elevator) && std::isfinite(s.aileron) && std::isfinite(s.rudder) &&
                      std::isfinite(s.throttle) && std::isfinite(s.elevator_trim) && std::isfinite(s.brake);
  if (!s.connected || !finite) {  // hold the last controls, say so
    for (int i = 0; i < kNumStates; ++i) xd_next[i] = xd[i];
    xd_next[kConn] = 0;
    return;
  }
  xd_next[kSe] = s.elevator;
  xd_next[kSa] = s.aileron;
  xd_next[kSr] = s.rudder;
  xd_next[kLever] = s.throttle;
  xd_next[kLeverValid] = s.throttle_valid ? 1 : 0;
  xd_next[kTe] = s.elevator_trim;
  xd_next[kConn] = 1;
  xd_next[kSeqState] = static_cast<double>(s.sequence);
  xd_next[kTimeState] = static_cast<double>(s.sampled_ns) * 1e-9;
  xd_next[kBrakeState] = std::clamp(s.brake, 0.0, 1.0);
}

namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::unique_ptr<Block> make_inceptor(const std::string& type, const std::string& name, const Config& p) {
  InceptorLimits l{};
  auto read = [&](const char* key, double fallback_deg, double* v) {
    *v = p.number(key, fallback_deg * kDeg, "rad");
    if (!(*v >= 0 && *v <= 60 * kDeg)) p.fail(key, "a deflection from 0 to 60 deg", p.describe(key));
  };
  read("elevator_max_rad", 25, &l.elevator_max_rad);
  read("aileron_max_rad", 15, &l.aileron_max_rad);
  read("rudder_max_rad", 20, &l.rudder_max_rad);
  read("elevator_trim_max_rad", 10, &l.elevator_trim_max_rad);
  return std::make_unique<InceptorBlock>(type, name, l);
}

const char* kEquations =
    "elevator_rad = trim_elevator_rad + elevator_max_rad*s_e + elevator_trim_max_rad*t_e\n"
    "aileron_rad = trim_aileron_rad + aileron_max_rad*s_a\n"
    "rudder_rad = trim_rudder_rad - rudder_max_rad*s_r   (right pedal = nose right)\n"
    "throttle = lever once moved, else trim_throttle\n"
    "brake = the held brake key/button, 0..1\n"
    "s_e, s_a, s_r in -1..1 (calibrated, dead band, expo), sampled once per step (ZOH);\n"
    "unplugged: the last values hold and connected_flag = 0";

}  // namespace

BlockType joystick_block_type() {
  return BlockType{"joystick", "io",
                   "an SDL2 joystick (stick, pedals, throttle; hot plug; calibrated per device)",
                   kEquations, "elevator_max_rad = \"25 deg\"\naileron_max_rad = \"15 deg\"\n",
                   [](const std::string& name, const Config& p, const LoadContext&) {
                     return make_inceptor("joystick", name, p);
                   }};
}

BlockType keyboard_block_type() {
  return BlockType{"keyboard", "io",
                   "the keyboard as stick and throttle (arrows/WASD, Q/E pedals, PgUp/PgDn throttle)",
                   kEquations, "rudder_max_rad = \"10 deg\"\n",
                   [](const std::string& name, const Config& p, const LoadContext&) {
                     return make_inceptor("keyboard", name, p);
                   }};
}

}  // namespace pheagle
