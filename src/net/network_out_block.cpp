#include "net/network_out_block.h"

namespace pheagle::net {

namespace {

struct VehicleInput {
  const char* name;
  const char* unit;
  double VehicleSnapshot::*target;
  const char* doc;
};

// The names of the 6-DOF's outputs (and the controls of its inputs), so the
// loader wires one to the other by name; the quaternion is read apart (4 wide).
const VehicleInput kVehicleInputs[] = {
    {"north_ft", "ft", &VehicleSnapshot::north_ft, "position north of the runway threshold"},
    {"east_ft", "ft", &VehicleSnapshot::east_ft, "position east"},
    {"alt_ft", "ft", &VehicleSnapshot::alt_ft, "altitude above the threshold"},
    {"phi_rad", "rad", &VehicleSnapshot::phi_rad, "bank (3-2-1 Euler)"},
    {"theta_rad", "rad", &VehicleSnapshot::theta_rad, "pitch attitude"},
    {"psi_rad", "rad", &VehicleSnapshot::psi_rad, "heading"},
    {"u_fps", "ft/s", &VehicleSnapshot::u_fps, "body x velocity"},
    {"v_fps", "ft/s", &VehicleSnapshot::v_fps, "body y velocity"},
    {"w_fps", "ft/s", &VehicleSnapshot::w_fps, "body z velocity"},
    {"p_radps", "rad/s", &VehicleSnapshot::p_radps, "roll rate"},
    {"q_radps", "rad/s", &VehicleSnapshot::q_radps, "pitch rate"},
    {"r_radps", "rad/s", &VehicleSnapshot::r_radps, "yaw rate"},
    {"vnorth_fps", "ft/s", &VehicleSnapshot::vnorth_fps, "velocity north"},
    {"veast_fps", "ft/s", &VehicleSnapshot::veast_fps, "velocity east"},
    {"vdown_fps", "ft/s", &VehicleSnapshot::vdown_fps, "velocity down"},
    {"vt_fps", "ft/s", &VehicleSnapshot::vt_fps, "true airspeed"},
    {"alpha_rad", "rad", &VehicleSnapshot::alpha_rad, "angle of attack"},
    {"beta_rad", "rad", &VehicleSnapshot::beta_rad, "sideslip"},
    {"qbar_psf", "psf", &VehicleSnapshot::qbar_psf, "dynamic pressure"},
    {"nz_g", "g", &VehicleSnapshot::nz_g, "normal load factor"},
    {"ny_g", "g", &VehicleSnapshot::ny_g, "lateral load factor"},
    {"elevator_rad", "rad", &VehicleSnapshot::elevator_rad, "elevator as the aircraft sees it"},
    {"aileron_rad", "rad", &VehicleSnapshot::aileron_rad, "aileron"},
    {"rudder_rad", "rad", &VehicleSnapshot::rudder_rad, "rudder"},
    {"throttle", "1", &VehicleSnapshot::throttle, "throttle 0..1"},
};

}  // namespace

const std::vector<std::string>& NetworkOutBlock::vehicle_input_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& v : kVehicleInputs) n.emplace_back(v.name);
    n.emplace_back("quat");
    n.emplace_back("sound_speed_fps");
    return n;
  }();
  return names;
}

NetworkOutBlock::NetworkOutBlock(std::string type, std::string name) : Block(std::move(type), std::move(name)) {
  for (const auto& v : kVehicleInputs)
    fields_.push_back(Field{declare_input(v.name, 1, v.unit, false, v.doc, true), v.target, 0});
  quat_ = declare_input("quat", 4, "1", false, "body-from-NED quaternion q0..q3 (unwired: identity)", true);
  sound_speed_ = declare_input("sound_speed_fps", 1, "ft/s", false, "speed of sound, for the Mach number (0: Mach 0)", true);
  declare_discrete_state("datagrams_sent", "1");
  channel_ = declare_host_binding(kHostKind);
}

void NetworkOutBlock::initialize(const BlockContext&, double*, double* xd) const { xd[0] = 0; }

void NetworkOutBlock::read_vehicle(const BlockContext& c, VehicleSnapshot& s) const {
  s.time_s = c.t_s();
  for (const Field& f : fields_) s.*(f.target) = c.in(f.port)[0];
  const double* q = c.in(quat_);
  const bool unwired = q[0] == 0 && q[1] == 0 && q[2] == 0 && q[3] == 0;
  s.q0 = unwired ? 1 : q[0], s.q1 = q[1], s.q2 = q[2], s.q3 = q[3];
  const double a = c.in(sound_speed_)[0];
  s.mach = a > 0 ? s.vt_fps / a : 0;
}

void NetworkOutBlock::calc_update(const BlockContext& c, double* xd_next) const {
  xd_next[0] = c.xd()[0];
  auto* channel = c.host<NetworkChannel>(channel_);
  if (!channel) return;
  VehicleSnapshot s;
  read_vehicle(c, s);
  xd_next[0] += channel->publish(s);
}

}  // namespace pheagle::net
