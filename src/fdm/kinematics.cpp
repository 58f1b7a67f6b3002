#include "fdm/kinematics.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/input_error.h"
#include "sim/units.h"

namespace pheagle {

namespace kinematics {

Eigen::Vector3d body_velocity(double vt_fps, double alpha_rad, double beta_rad) {
  const double cb = std::cos(beta_rad);
  return vt_fps * Eigen::Vector3d(std::cos(alpha_rad) * cb, std::sin(beta_rad), std::sin(alpha_rad) * cb);
}

Eigen::Quaterniond quat_from_euler(double phi_rad, double theta_rad, double psi_rad) {
  // Body -> NED is R = Rz(psi) Ry(theta) Rx(phi) (yaw, then pitch, then roll).
  return Eigen::Quaterniond(Eigen::AngleAxisd(psi_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(theta_rad, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(phi_rad, Eigen::Vector3d::UnitX()));
}

Eigen::Vector3d euler_from_quat(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double phi = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  // Clamped: rounding can put |sin theta| a hair above 1 at the vertical.
  const double theta = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  const double psi = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {phi, theta, psi};
}

Eigen::Vector4d quat_derivative(const Eigen::Quaterniond& q, const Eigen::Vector3d& w) {
  // 1/2 q (x) (0, w), written out (Hamilton product).
  const double qw = q.w(), qx = q.x(), qy = q.y(), qz = q.z();
  return 0.5 * Eigen::Vector4d(-qx * w.x() - qy * w.y() - qz * w.z(),
                               qw * w.x() + qy * w.z() - qz * w.y(),
                               qw * w.y() + qz * w.x() - qx * w.z(),
                               qw * w.z() + qx * w.y() - qy * w.x());
}

}  // namespace kinematics

namespace {
// State layout.
constexpr int kN = 0, kE = 1, kD = 2, kQ0 = 3;

Eigen::Quaterniond quat_of(const double* x) {
  return Eigen::Quaterniond(x[kQ0], x[kQ0 + 1], x[kQ0 + 2], x[kQ0 + 3]);
}
}  // namespace

Kinematics::Kinematics(std::string name, KinematicsInitial init)
    : Block("kinematics", std::move(name)) {
  p_ = declare_input("p_radps", 1, "rad/s", false, "body roll rate", true);
  q_ = declare_input("q_radps", 1, "rad/s", false, "body pitch rate", true);
  r_ = declare_input("r_radps", 1, "rad/s", false, "body yaw rate", true);
  // Feedthrough only for the velocity outputs; position and attitude are states.
  vt_ = declare_input("vt_fps", 1, "ft/s", true, "total airspeed (trim + perturbation)", true);
  alpha_ = declare_input("alpha_rad", 1, "rad", true, "angle of attack (trim + perturbation)", true);
  beta_ = declare_input("beta_rad", 1, "rad", true, "sideslip angle", true);
  u_ = declare_input("u_fps", 1, "ft/s", true, "body x velocity added to vt's", true);
  v_ = declare_input("v_fps", 1, "ft/s", true, "body y velocity added to vt's", true);
  w_ = declare_input("w_fps", 1, "ft/s", true, "body z velocity added to vt's", true);

  north_ = declare_output("north_ft", 1, "ft", false, "position north of the runway threshold");
  east_ = declare_output("east_ft", 1, "ft", false, "position east of the runway threshold");
  alt_ = declare_output("alt_ft", 1, "ft", false, "altitude above the runway (-down)");
  phi_ = declare_output("phi_rad", 1, "rad", false, "bank angle (3-2-1 Euler)");
  theta_ = declare_output("theta_rad", 1, "rad", false, "pitch attitude (3-2-1 Euler)");
  psi_ = declare_output("psi_rad", 1, "rad", false, "heading, (-pi, pi] (3-2-1 Euler)");
  quat_ = declare_output("quat", 4, "1", false, "attitude quaternion body -> NED [w x y z]");
  vn_ = declare_output("vnorth_fps", 1, "ft/s", true, "velocity north");
  ve_ = declare_output("veast_fps", 1, "ft/s", true, "velocity east");
  vd_ = declare_output("vdown_fps", 1, "ft/s", true, "velocity down (climb rate = -vdown)");
  speed_ = declare_output("vt_fps", 1, "ft/s", true, "speed |v_body| (the airspeed: no wind)");

  declare_continuous_state("north_ft", "ft");
  declare_continuous_state("east_ft", "ft");
  declare_continuous_state("down_ft", "ft");
  const int q0 = declare_quaternion_state("");  // q0..q3, renormalized by the framework
  PHEAGLE_ASSERT(q0 == kQ0);

  north0_ = declare_param("north_ft", init.north_ft, "ft", false, "initial position north");
  east0_ = declare_param("east_ft", init.east_ft, "ft", false, "initial position east");
  alt0_ = declare_param("alt_ft", init.alt_ft, "ft", false, "initial altitude");
  phi0_ = declare_param("phi", init.phi_rad, "rad", false, "initial bank angle");
  theta0_ = declare_param("theta", init.theta_rad, "rad", false, "initial pitch attitude");
  psi0_ = declare_param("psi", init.psi_rad, "rad", false, "initial heading");
}

void Kinematics::initialize(const BlockContext& c, double* x, double* xd) const {
  (void)xd;
  x[kN] = c.param(north0_);
  x[kE] = c.param(east0_);
  x[kD] = -c.param(alt0_);
  const Eigen::Quaterniond q =
      kinematics::quat_from_euler(c.param(phi0_), c.param(theta0_), c.param(psi0_));
  x[kQ0] = q.w();
  x[kQ0 + 1] = q.x();
  x[kQ0 + 2] = q.y();
  x[kQ0 + 3] = q.z();
}

void Kinematics::calc_state_outputs(const BlockContext& c) const {
  const double* x = c.x();
  c.out(north_)[0] = x[kN];
  c.out(east_)[0] = x[kE];
  c.out(alt_)[0] = -x[kD];
  // Solver stages see unnormalized quaternions; the angles use the unit one.
  const Eigen::Quaterniond q = quat_of(x).normalized();
  const Eigen::Vector3d e = kinematics::euler_from_quat(q);
  c.out(phi_)[0] = e.x();
  c.out(theta_)[0] = e.y();
  c.out(psi_)[0] = e.z();
  double* qo = c.out(quat_);
  qo[0] = q.w();
  qo[1] = q.x();
  qo[2] = q.y();
  qo[3] = q.z();
}

Eigen::Vector3d Kinematics::ned_velocity(const BlockContext& c) const {
  const Eigen::Vector3d vb =
      kinematics::body_velocity(c.in(vt_)[0], c.in(alpha_)[0], c.in(beta_)[0]) +
      Eigen::Vector3d(c.in(u_)[0], c.in(v_)[0], c.in(w_)[0]);
  return quat_of(c.x()).normalized() * vb;
}

void Kinematics::calc_direct_outputs(const BlockContext& c) const {
  const Eigen::Vector3d v = ned_velocity(c);
  c.out(vn_)[0] = v.x();
  c.out(ve_)[0] = v.y();
  c.out(vd_)[0] = v.z();
  c.out(speed_)[0] = v.norm();  // a rotation keeps the length: |v_ned| = |v_body|
}

void Kinematics::calc_derivatives(const BlockContext& c, double* xdot) const {
  const Eigen::Vector3d v = ned_velocity(c);
  xdot[kN] = v.x();
  xdot[kE] = v.y();
  xdot[kD] = v.z();
  const Eigen::Vector4d qd = kinematics::quat_derivative(
      quat_of(c.x()), Eigen::Vector3d(c.in(p_)[0], c.in(q_)[0], c.in(r_)[0]));
  for (int i = 0; i < 4; ++i) xdot[kQ0 + i] = qd(i);
}

namespace {

std::unique_ptr<Block> make_kinematics(const std::string& name, const Config& params,
                                       const LoadContext&) {
  KinematicsInitial init;
  init.north_ft = params.number("north_ft", 0.0, "ft");
  init.east_ft = params.number("east_ft", 0.0, "ft");
  init.alt_ft = params.number("alt_ft", 0.0, "ft");
  init.phi_rad = params.number("phi", 0.0, "rad");
  init.theta_rad = params.number("theta", 0.0, "rad");
  init.psi_rad = params.number("psi", 0.0, "rad");
  return std::make_unique<Kinematics>(name, init);
}

}  // namespace

BlockType kinematics_block_type() {
  return BlockType{
      "kinematics", "linear",
      "position and attitude from body rates, airspeed, alpha and beta (the thesis's Euler block)",
      "v_body = vt [cos a cos b, sin b, sin a cos b] + [u v w]\n"
      "[N E D]' = R(q) v_body,  q' = 1/2 q (x) [0 p q r],  |q| = 1 after each step\n"
      "alt = -D; phi, theta, psi = 3-2-1 Euler angles of q",
      "alt_ft = 1000\n"
      "north_ft = -5000\n"
      "theta = \"2 deg\"\n"
      "psi = \"90 deg\"\n",
      make_kinematics};
}

}  // namespace pheagle
