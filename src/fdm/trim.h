#pragma once
// Trim of the SAD 6-DOF (fdm/sixdof_model.h): the controls, throttle and
// attitude that hold a steady flight condition, as a pure function of the
// immutable model and a request.
//
// Flight conditions (NED flat earth, heading north at the trim instant):
//   straight and level        gamma = 0, turn rate 0
//   steady climb / descent    gamma != 0 (flight path angle, + up)
//   steady coordinated turn   a turn rate psidot, or a bank angle phi
//
// Unknowns z (7): alpha, elevator, aileron, rudder, throttle, theta, and phi
// (turn rate given) or psidot (bank given). beta = 0 is imposed: this is the
// coordination condition (Stevens & Lewis, Aircraft Control and Simulation,
// 3.6). With the SAD's side force (Cybeta beta + CydA dA + CydR dR + rate
// terms) it also leaves the lateral specific force at the rudder and aileron
// deflections the turn needs; for SADs with CydA = CydR = Cyp = Cyr = 0 (the
// Navion) beta = 0 and ny = 0 are the same condition.
// Given V, alpha, beta: u = V ca cb, v = V sb, w = V sa cb. Body rates of a
// steady turn (psidot about the vertical, thetadot = phidot = 0):
//   p = -psidot sin(theta),  q = psidot sin(phi) cos(theta),  r = psidot cos(phi) cos(theta)
// Residuals r (7), all zero at trim:
//   udot, vdot, wdot (ft/s^2), pdot, qdot, rdot (rad/s^2) of the 6-DOF, and
//   the flight-path constraint  -(C_bn^T v)_down - V sin(gamma)  (ft/s).
// Solver: Levenberg-Marquardt (Marquardt's diagonal scaling) on r(z) with a
// central-difference Jacobian (steps scaled to each unknown), iterated until
// max |r| < tolerance (1e-10 by default).
//
// A trim is refused (InputError naming the request, what it needed and what
// the limits are) when the solver cannot bring the residuals below the
// tolerance, or the solution leaves the model's range: |alpha| > alpha_max
// (the SAD is linear about one point; 20 deg by default, above any stall),
// throttle outside [throttle_min, throttle_max], a surface beyond its limit.
// Too slow shows up as alpha beyond its limit, too fast or too steep a climb
// as throttle above full.
#include <optional>
#include <string>

#include "fdm/rigid_body.h"
#include "fdm/sixdof_model.h"
#include "sim/input_error.h"

namespace pheagle {

class Us76Atmosphere;

struct TrimRequest {
  double vt_fps = 0;          // true airspeed (no wind)
  double alt_ft = 0;          // altitude (the caller's density goes with it)
  double density_slugft3 = 0; // air density at alt_ft
  double gamma_rad = 0;       // flight path angle, + climbing
  // At most one of the two; neither = wings level, straight.
  std::optional<double> bank_rad;
  std::optional<double> turn_rate_radps;  // psidot, + to the right
  // Where the request came from, for messages ("scenario.toml:12", "--speed").
  SourcePlace where;
  std::string describe() const;  // "175 ft/s at 1000 ft, gamma 0 deg, straight"
};

struct TrimLimits {
  double alpha_max_rad = 20.0 * 0.017453292519943295;
  double elevator_max_rad = 25.0 * 0.017453292519943295;
  double aileron_max_rad = 20.0 * 0.017453292519943295;
  double rudder_max_rad = 25.0 * 0.017453292519943295;
  double throttle_min = 0.0;
  double throttle_max = 1.0;
  double bank_max_rad = 80.0 * 0.017453292519943295;
};

struct TrimOptions {
  TrimLimits limits;
  double tolerance = 1e-10;  // max |residual|, ft/s^2, rad/s^2, ft/s
  int max_iterations = 100;
};

struct TrimResult {
  RigidBodyState state;  // position (0, 0, -alt), body velocity and rates, attitude
  SixDofInputs inputs;   // the trimmed controls, throttle and density
  double alpha_rad = 0, beta_rad = 0;
  double phi_rad = 0, theta_rad = 0, psi_rad = 0;
  double gamma_rad = 0, turn_rate_radps = 0;
  // udot vdot wdot (ft/s^2), pdot qdot rdot (rad/s^2), flight path (ft/s).
  Eigen::Matrix<double, 7, 1> residual = Eigen::Matrix<double, 7, 1>::Zero();
  double max_residual = 0;
  int iterations = 0;
  // n = (L + T sin alpha) / W, the specific force normal to the flight path
  // (wind axes' -z) over g0: 1 in level flight, cos(gamma) in a steady climb,
  // 1/cos(phi) in a level turn.
  double load_factor_g = 0;
};

// Throws InputError when the request itself is bad (V <= 0, density <= 0,
// both bank and turn rate, bank beyond its limit) or no trim exists.
TrimResult trim_sixdof(const SixDofModel& model, const TrimRequest& request,
                       const TrimOptions& options = {});

// Density of a US76 atmosphere at an altitude in ft, slug/ft^3 (for requests).
double density_at_slugft3(const Us76Atmosphere& atmosphere, double alt_ft);

// The 6-DOF's residual vector at a trim result (recomputed from the state and
// inputs, independently of the solver's own bookkeeping).
Eigen::Matrix<double, 6, 1> sixdof_accelerations(const SixDofModel& model, const RigidBodyState& x,
                                                 const SixDofInputs& in);

}  // namespace pheagle
