#pragma once
// The kinematics block (the thesis's "Euler block"): gives a linear model,
// which only supplies rates and aerodynamic angles, a place and an attitude in
// the world. Flat earth, NED, runway threshold at the origin.
//
// @system kinematics
//   Inputs (none feedthrough for position/attitude):
//     p_radps, q_radps, r_radps   body rates
//     vt_fps                      total airspeed (trim speed + perturbation)
//     alpha_rad, beta_rad         angle of attack, sideslip (total)
//     u_fps, v_fps, w_fps         body velocity added to the one from vt,
//                                 alpha, beta (a hover model's perturbations,
//                                 where alpha and beta are not defined)
//   All are optional: unconnected reads 0 (a pitch-only model).
//   States: north_ft, east_ft, down_ft, q0, q1, q2, q3 (unit quaternion,
//           body -> NED, scalar first). The quaternion has no singularity:
//           the model loops through theta = +-90 deg.
//   Outputs (state outputs: a model may feed back through them without an
//   algebraic loop):
//     north_ft, east_ft, alt_ft (= -down), phi_rad, theta_rad, psi_rad
//     (3-2-1 Euler angles from the quaternion, psi in (-pi, pi]), quat (4)
//   Direct outputs (read the velocity inputs): vnorth_fps, veast_fps, vdown_fps,
//     vt_fps = |v_body| (the speed the HUD shows; no wind).
//   Equations:
//     v_body = vt [cos(alpha) cos(beta), sin(beta), sin(alpha) cos(beta)]
//              + [u, v, w]
//     [N E D]' = R(q) v_body                      (body -> NED)
//     q' = 1/2 q (x) [0, p, q, r]                 (quaternion product)
//     q <- q / |q| after every step (a declared quaternion state)
//   Params: north_ft, east_ft, alt_ft, phi, theta, psi (initial position and
//   attitude; angles unit-aware, e.g. "10 deg").
#include <array>

#include <Eigen/Geometry>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

// Pure kinematics, for the block and its tests.
namespace kinematics {
// Body-axis velocity from airspeed and aerodynamic angles.
Eigen::Vector3d body_velocity(double vt_fps, double alpha_rad, double beta_rad);
// Quaternion (body -> NED) from 3-2-1 Euler angles, and back.
Eigen::Quaterniond quat_from_euler(double phi_rad, double theta_rad, double psi_rad);
Eigen::Vector3d euler_from_quat(const Eigen::Quaterniond& q);  // phi, theta, psi
// q' for body rates w = (p, q, r): 1/2 q (x) (0, w), as [w x y z].
Eigen::Vector4d quat_derivative(const Eigen::Quaterniond& q, const Eigen::Vector3d& w_radps);
}  // namespace kinematics

struct KinematicsInitial {
  double north_ft = 0, east_ft = 0, alt_ft = 0;
  double phi_rad = 0, theta_rad = 0, psi_rad = 0;
};

class Kinematics final : public Block {
 public:
  Kinematics(std::string name, KinematicsInitial init);

  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_state_outputs(const BlockContext& c) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;

 private:
  // NED velocity from the current inputs and the state's attitude.
  Eigen::Vector3d ned_velocity(const BlockContext& c) const;

  InputPort p_, q_, r_, vt_, alpha_, beta_, u_, v_, w_;
  OutputPort north_, east_, alt_, phi_, theta_, psi_, quat_;
  OutputPort vn_, ve_, vd_, speed_;
  // The initial condition, fixed at load (initialize reads the context's values).
  Param north0_, east0_, alt0_, phi0_, theta0_, psi0_;
};

BlockType kinematics_block_type();

}  // namespace pheagle
