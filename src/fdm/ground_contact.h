#pragma once
// ground_contact: landing gear (and any other contact point: a tail bumper,
// a wing tip) against a flat ground, as external force and moment for the
// 6-DOF's force_body_lbf / moment_body_ftlbf inputs. The airplane stands,
// rolls, brakes, steers and takes off on it; a point driven far below the
// ground is reported as a crash instead of flying through the earth.
//
// @system ground_contact
//   Inputs (feedthrough; from the 6-DOF's STATE outputs, so no algebraic loop):
//     alt_ft (1, ft)                        cg altitude
//     quat (4, "1")                         body-from-NED quaternion (normalized here)
//     u_fps, v_fps, w_fps (1, ft/s)         body velocity
//     p_radps, q_radps, r_radps (1, rad/s)  body rates
//     brake (1, "1", optional)              0 off .. 1 full, on every braked point
//     rudder_rad (1, rad, optional)         steers the steerable points
//   Direct outputs:
//     force_body_lbf (3, lbf)       sum of the contact forces, body axes
//     moment_body_ftlbf (3, ft-lbf) their moment about the cg, body axes
//     on_ground_flag (1, "1")       1 while any point touches the ground
//     weight_on_wheels_lbf (1, lbf) sum of the normal forces
//     compression_ft (n, ft)        per point: depth below the ground, >= 0
//     normal_lbf (n, lbf)           per point: normal force
//     crashed_flag (1, "1")         1 from the first step a point went deeper
//                                   than crash_depth_ft (latched until reset);
//                                   declared OutputMeaning::crashed_flag
//     roll_fps (n, ft/s)            per point: ground speed along the wheel
//     brake_hold_lbf (n, lbf)       per point: what a held brake can resist
//                                   now, (rolling_mu + brake_mu brake) N (0
//                                   where no brake acts)
//   Discrete states (1 + n): crashed (the latch), and per point the fore-aft
//   deflection of a held braked tire, d_i (ft); reset and snapshots restore them.
//   Per point i (n = rows of points_body_ft), with C = C_bn(quat):
//     r_i = points_body_ft[i] (x fwd, y right, z down from the cg; a wheel's
//           point is its tire bottom with the strut fully extended)
//     delta_i = -alt_ft + (C^T r_i)_down + ground_alt_ft      (depth, + = in contact)
//     vp = C^T (v + omega x r_i)                              (point velocity, NED)
//     N_i = max(0, k_i delta_i + c_i vp_down)   when delta_i > 0, else 0
//     wheel heading: body x turned by the steer angle about body z,
//       steer = clamp(-steering_deg_per_rad rudder_rad, +-max_steer_deg) on
//       steerable points (positive rudder yaws the nose left in the SAD
//       convention, so it steers left; + steer = right), projected on the ground
//       plane: unit e_roll, and e_side to its right.
//     v_roll = vp . e_roll, v_side = vp . e_side
//     F_roll = -(rolling_mu_i + braked_i brake_mu brake) N_i sat(v_roll / slip_speed_fps)
//     F_side = -side_mu_i N_i sat(v_side / max(|v_roll| tan(side_slip_angle), slip_speed_fps))
//       sat(x) = clamp(x, -1, 1): linear below the slip speed (no stick-slip
//       chatter at rest), Coulomb above it. Where a brake acts (braked_i,
//       brake > 0) the tire also holds: with H_i = brake_hold_lbf,
//         F_roll = clamp(-k_b d_i - (H_i / slip_speed_fps) v_roll, -H_i, H_i)
//         d_i(next step) = clamp(d_i + v_roll dt, -H_i / k_b, H_i / k_b)
//       (k_b = brake_stiffness_lbf_per_ft; a bristle model): a push the
//       brakes can resist deflects the tire by F / k_b and stops, instead of
//       creeping at F slip_speed / (mu N); above H_i it slides as before.
//       Sideways a tire's slip angle law,
//       full force at side_slip_angle. |(F_roll, F_side)| is held to
//       max(side_mu_i, mu_roll) N_i (friction circle).
//     F = C (F_roll e_roll + F_side e_side - N_i down), applied at the ground
//       contact r_i - C (0, 0, delta_i); M = sum (r_contact x F).
//   Params: points_body_ft (n x 3); per point (n numbers, or one for all):
//     spring_lbf_per_ft, damping_lbf_per_fps (required),
//     braked (0/1, default 0), steerable (0/1, default 0),
//     rolling_mu (0.02), side_mu (0.7); scalars: ground_alt_ft (0),
//     brake_mu (0.4), slip_speed_fps (0.5), side_slip_angle (10 deg),
//     steering_deg_per_rad (0), max_steer_deg (10), crash_depth_ft (1),
//     brake_stiffness_lbf_per_ft (20000).
//     All but the geometry are tunable.
//   Choosing k and c (docs/scenarios.md): a point carrying the static load W_i
//   compresses W_i / k_i; the heave frequency is sqrt(sum k / m), and
//   c_i = 2 zeta sqrt(k_i W_i / g) gives damping ratio zeta. RK4 at dt is
//   stable for |lambda| dt < 2.78, accurate well below 1. The slip speed
//   bounds the friction's stiffness too: mu N / (slip_speed m_eff) must stay
//   well below 2.78 / dt (m_eff ~ m / 2.4 sideways for the Navion).
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

struct GroundContactParams {
  std::vector<double> points_body_ft;  // 3 n: x y z per point
  std::vector<double> spring_lbf_per_ft, damping_lbf_per_fps;
  std::vector<double> braked, steerable;  // 0 or 1
  std::vector<double> rolling_mu, side_mu;
  double ground_alt_ft = 0;
  double brake_mu = 0.4;
  double slip_speed_fps = 0.5;
  double side_slip_angle_rad = 10.0 / 57.29577951308232;
  double steering_deg_per_rad = 0;
  double max_steer_deg = 10;
  double crash_depth_ft = 1;
  double brake_stiffness_lbf_per_ft = 20000;  // a held braked tire, fore and aft
  int count() const { return static_cast<int>(points_body_ft.size() / 3); }
};

class GroundContactBlock final : public Block {
 public:
  // The factory checks user input; the constructor asserts consistency.
  GroundContactBlock(std::string name, GroundContactParams params);

  // The parameters as loaded; the values flown (all but the geometry are
  // tunable) live in each context.
  const GroundContactParams& params_in_use() const { return p_; }

  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;
  void on_params_changed(const BlockContext& c) const override;
  void prepare(double base_dt_s) override { dt_s_ = base_dt_s; }

 private:
  GroundContactParams p_;  // at load; the geometry (points_body_ft) is read from here
  double dt_s_ = 0;
  CacheSlot derived_;  // tan(side_slip_angle)
  struct Ports {
    InputPort alt, quat, u, v, w, p, q, r, brake, rudder;
    OutputPort force, moment, on_ground, wow, compression, normal, crashed, roll_speed, hold;
  } port_{};
  struct Params {
    Param spring, damping, braked, steerable, rolling_mu, side_mu;  // per point
    Param ground_alt, brake_mu, slip_speed, side_slip_angle, steering, max_steer, crash_depth,
        brake_stiffness;
  } param_{};
};

BlockType ground_contact_block_type();

}  // namespace pheagle
