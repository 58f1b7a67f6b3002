#include "cab/cab_inceptor_block.h"

#include <cmath>
#include <numbers>

#include "cab/cab_file.h"
#include "cab/cab_station.h"
#include "sim/config.h"

namespace pheagle::cab {

namespace {

// The cab file's A/D names of the channels the block reads, in Channel order.
constexpr const char* kChannelNames[] = {
    "pitch_command_nd",       "roll_command_nd",          "yaw_command_nd",         "right_throttle_nd",
    "left_throttle_nd",       "pitch_force_nd",           "roll_force_nd",          "yaw_force_nd",
    "pitch_trim_deflection_nd", "pitch_trim_position_nd", "roll_trim_deflection_nd", "roll_trim_position_nd",
    "yaw_trim_position_nd",   "pitch_velocity_nd",        "roll_velocity_nd",       "yaw_velocity_nd"};

constexpr double kDeg = std::numbers::pi / 180;

}  // namespace

std::shared_ptr<const CabDefinition> load_block_cab_file(const Config& p, const LoadContext& load) {
  const std::string name = p.string("cab_file", "cab/pheagle2.toml");
  const auto path = find_model_file(name, load);
  if (!path) p.fail("cab_file", "a cab file in aircraft/, beside the scenario or as written", "\"" + name + "\"");
  return std::make_shared<const CabDefinition>(load_cab_file(*path));
}

CabInceptorBlock::CabInceptorBlock(std::string name, std::shared_ptr<const CabDefinition> cab, CabInceptorLimits limits)
    : Block("cab_inceptor", std::move(name)), cab_(std::move(cab)), throttle_from_levers_(limits.throttle_from_levers) {
  for (int i = 0; i < kNumChannels; ++i) index_[static_cast<std::size_t>(i)] = cab_->ad_index(kChannelNames[i]);
  trim_elevator_ = declare_input("trim_elevator_rad", 1, "rad", true, "elevator the stick flies about (trim)", true);
  trim_aileron_ = declare_input("trim_aileron_rad", 1, "rad", true, "aileron the stick flies about (trim)", true);
  trim_rudder_ = declare_input("trim_rudder_rad", 1, "rad", true, "rudder the pedals fly about (trim)", true);
  trim_throttle_ = declare_input("trim_throttle", 1, "1", true, "throttle when the levers are not flown", true);
  elevator_ = declare_output("elevator_rad", 1, "rad", true, "elevator, + trailing edge down (stick forward)");
  aileron_ = declare_output("aileron_rad", 1, "rad", true, "aileron, + rolls right (stick right)");
  rudder_ = declare_output("rudder_rad", 1, "rad", true, "rudder, + yaws the nose left (left pedal)");
  throttle_ = declare_output("throttle", 1, "1", true, "throttle, 0 idle .. 1 full");
  stick_ = declare_output("stick", 3, "1", false, "normalized pitch (+ forward), roll (+ right), pedals (+ right)");
  connected_ = declare_output("connected_flag", 1, "1", false, "1 while the cab station delivers fresh scans");
  fault_ = declare_output("fault_flag", 1, "1", false, "1 while a card times out or the I/O node is silent");
  throttles_ = declare_output("throttles", 2, "1", false, "right, left throttle lever 0..1");
  forces_ = declare_output("forces", 3, "1", false, "pitch, roll, yaw stick force -1..1");
  trims_ = declare_output("trims", 5, "1", false,
                          "pitch trim deflection, pitch trim position, roll trim deflection, roll trim position, "
                          "yaw trim position -1..1");
  velocities_ = declare_output("velocities", 3, "1", false, "pitch, roll, yaw stick velocity -1..1");
  set_meaning(stick_, OutputMeaning::inceptor_stick);
  set_meaning(connected_, OutputMeaning::inceptor_connected);
  set_feedthrough(elevator_, {trim_elevator_});
  set_feedthrough(aileron_, {trim_aileron_});
  set_feedthrough(rudder_, {trim_rudder_});
  set_feedthrough(throttle_, {trim_throttle_});
  for (const AdChannel& ch : cab_->ad_channels) declare_discrete_state(ch.name, "1");
  connected_state_ = declare_discrete_state("connected", "1");
  fault_state_ = declare_discrete_state("fault", "1");
  levers_state_ = declare_discrete_state("levers_valid", "1");
  elevator_max_ = declare_param("elevator_max_rad", limits.elevator_max_rad, "rad", true, "elevator at full stick");
  aileron_max_ = declare_param("aileron_max_rad", limits.aileron_max_rad, "rad", true, "aileron at full stick");
  rudder_max_ = declare_param("rudder_max_rad", limits.rudder_max_rad, "rad", true, "rudder at full pedal");
  station_ = declare_host_binding(cab_station_binding);
}

double CabInceptorBlock::value(const double* xd, Channel ch) const {
  const int i = index_[static_cast<std::size_t>(ch)];
  return i >= 0 ? xd[i] : 0.0;
}

void CabInceptorBlock::calc_state_outputs(const BlockContext& c) const {
  const double* xd = c.xd();
  double* st = c.out(stick_);
  st[0] = value(xd, kPitch), st[1] = value(xd, kRoll), st[2] = value(xd, kYaw);
  *c.out(connected_) = xd[connected_state_];
  *c.out(fault_) = xd[fault_state_];
  double* th = c.out(throttles_);
  th[0] = value(xd, kRightThrottle), th[1] = value(xd, kLeftThrottle);
  double* f = c.out(forces_);
  f[0] = value(xd, kPitchForce), f[1] = value(xd, kRollForce), f[2] = value(xd, kYawForce);
  double* tr = c.out(trims_);
  for (int i = 0; i < 5; ++i) tr[i] = value(xd, static_cast<Channel>(kPitchTrimDeflection + i));
  double* v = c.out(velocities_);
  v[0] = value(xd, kPitchVelocity), v[1] = value(xd, kRollVelocity), v[2] = value(xd, kYawVelocity);
}

void CabInceptorBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* xd = c.xd();
  *c.out(elevator_) = *c.in(trim_elevator_) + c.param(elevator_max_) * value(xd, kPitch);
  *c.out(aileron_) = *c.in(trim_aileron_) + c.param(aileron_max_) * value(xd, kRoll);
  *c.out(rudder_) = *c.in(trim_rudder_) - c.param(rudder_max_) * value(xd, kYaw);
  *c.out(throttle_) = throttle_from_levers_ && xd[levers_state_] != 0 ? 0.5 * (value(xd, kRightThrottle) + value(xd, kLeftThrottle))
                                            : *c.in(trim_throttle_);
}

void CabInceptorBlock::calc_update(const BlockContext& c, double* xd_next) const {
  const double* xd = c.xd();
  const int n = static_cast<int>(cab_->ad_channels.size());
  for (int i = 0; i < n + 3; ++i) xd_next[i] = xd[i];
  // Bound by the program running the scenario (null: a scratch context, or no station).
  CabStation* station = c.host<CabStation>(station_);
  if (station == nullptr) {
    xd_next[connected_state_] = 0;
    return;
  }
  station->read_inputs(c.t_s());
  const bool fault = station->fault();
  xd_next[fault_state_] = fault ? 1 : 0;
  xd_next[connected_state_] = fault ? 0 : 1;
  if (fault) return;  // hold the last controls, say so
  xd_next[levers_state_] = 1;
  const AdValues& v = station->ad_values();
  for (int i = 0; i < n; ++i) xd_next[i] = std::isfinite(v[static_cast<std::size_t>(i)]) ? v[static_cast<std::size_t>(i)] : xd[i];
}

namespace {

const char* kEquations =
    "elevator_rad = trim_elevator_rad + elevator_max_rad*s_e\n"
    "aileron_rad = trim_aileron_rad + aileron_max_rad*s_a\n"
    "rudder_rad = trim_rudder_rad - rudder_max_rad*s_r   (right pedal = nose right)\n"
    "throttle = (right_throttle_nd + left_throttle_nd)/2 once a scan came (throttle_from_levers = 1),\n"
    "  else trim_throttle\n"
    "s_e, s_a, s_r = the cab file's pitch_command_nd, roll_command_nd, yaw_command_nd:\n"
    "  volts -> calibration (centre, ends, dead band) -> negation (roll, rudder) -> range,\n"
    "  smoothed by a first-order lag of cutoff smoothing_cutoff_Hz (thesis: 0.4/0.6 at 24 Hz = 1.951 Hz)\n"
    "  (docs/cab.md); sampled once per step from the cab station (ZOH).\n"
    "fault (a card timed out, the I/O node silent > 50 ms): the last values hold,\n"
    "  connected_flag = 0, fault_flag = 1.\n"
    "Parameters (not tunable): cab_file (\"cab/pheagle2.toml\"), throttle_from_levers (1).\n"
    "The station: the scenario's [cab] table (backend = sim|port|comedi, node = \"host:port\",\n"
    "  replay_csv, timeout_ms); docs/cab.md. Source: thesis I/O chapter.";

}  // namespace

BlockType cab_inceptor_block_type() {
  return BlockType{
      "cab_inceptor", "io",
      "the cab's stick, pedals and throttles through the A/D card (or an I/O node); replaces the joystick block",
      kEquations, "elevator_max_rad = \"25 deg\"\n",
      [](const std::string& name, const Config& p, const LoadContext& load) -> std::unique_ptr<Block> {
        CabInceptorLimits l{};
        auto read = [&](const char* key, double fallback_deg, double* v) {
          *v = p.number(key, fallback_deg * kDeg, "rad");
          if (!(*v >= 0 && *v <= 60 * kDeg)) p.fail(key, "a deflection from 0 to 60 deg", p.describe(key));
        };
        read("elevator_max_rad", 25, &l.elevator_max_rad);
        read("aileron_max_rad", 15, &l.aileron_max_rad);
        read("rudder_max_rad", 20, &l.rudder_max_rad);
        l.throttle_from_levers = p.boolean("throttle_from_levers", true);
        auto cab = load_block_cab_file(p, load);
        for (const char* required : {"pitch_command_nd", "roll_command_nd", "yaw_command_nd"})
          if (cab->ad_index(required) < 0)
            p.fail("cab_file", std::string("a cab file with an A/D channel named ") + required, cab->file);
        return std::make_unique<CabInceptorBlock>(name, std::move(cab), l);
      }};
}

}  // namespace pheagle::cab
