#include "fdm/ground_contact.h"

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "fdm/rigid_body.h"
#include "sim/units.h"

namespace pheagle {

namespace {

double sat(double x) { return std::clamp(x, -1.0, 1.0); }

}  // namespace

GroundContactBlock::GroundContactBlock(std::string name, GroundContactParams params)
    : Block("ground_contact", std::move(name)), p_(std::move(params)) {
  const int n = p_.count();
  const auto un = static_cast<size_t>(n);
  PHEAGLE_ASSERT(n >= 1 && p_.points_body_ft.size() == 3 * un);
  for (const auto* v : {&p_.spring_lbf_per_ft, &p_.damping_lbf_per_fps, &p_.braked, &p_.steerable,
                        &p_.rolling_mu, &p_.side_mu})
    PHEAGLE_ASSERT(v->size() == un);
  Ports& P = port_;
  P.alt = declare_input("alt_ft", 1, "ft", true, "cg altitude (the 6-DOF's alt_ft)");
  P.quat = declare_input("quat", 4, "1", true, "body-from-NED quaternion (the 6-DOF's quat)");
  P.u = declare_input("u_fps", 1, "ft/s", true, "body x velocity");
  P.v = declare_input("v_fps", 1, "ft/s", true, "body y velocity");
  P.w = declare_input("w_fps", 1, "ft/s", true, "body z velocity");
  P.p = declare_input("p_radps", 1, "rad/s", true, "roll rate");
  P.q = declare_input("q_radps", 1, "rad/s", true, "pitch rate");
  P.r = declare_input("r_radps", 1, "rad/s", true, "yaw rate");
  P.brake = declare_input("brake", 1, "1", true, "wheel brakes 0 off .. 1 full (braked points)", true);
  P.rudder = declare_input("rudder_rad", 1, "rad", true,
                           "rudder, + yaws the nose left: steers the steerable points left", true);

  P.force = declare_output("force_body_lbf", 3, "lbf", true, "contact force, body axes");
  P.moment = declare_output("moment_body_ftlbf", 3, "ft-lbf", true,
                            "moment of the contact forces about the cg, body axes");
  P.on_ground = declare_output("on_ground_flag", 1, "1", true, "1 while any point touches the ground");
  P.wow = declare_output("weight_on_wheels_lbf", 1, "lbf", true, "sum of the normal forces");
  P.compression = declare_output("compression_ft", n, "ft", true, "depth of each point below the ground (>= 0)");
  P.normal = declare_output("normal_lbf", n, "lbf", true, "normal force of each point");
  P.crashed = declare_output("crashed_flag", 1, "1", true,
                             "1 once a point went deeper than crash_depth_ft (latched until reset)");
  P.roll_speed = declare_output("roll_fps", n, "ft/s", true, "ground speed of each point along its wheel");
  P.hold = declare_output("brake_hold_lbf", n, "lbf", true,
                          "fore-aft force each held brake can resist now (0 where no brake acts)");
  declare_discrete_state("crashed", "1");
  for (int i = 0; i < n; ++i) declare_discrete_state("brake_deflection_" + std::to_string(i) + "_ft", "ft");

  set_meaning(P.crashed, OutputMeaning::crashed_flag);

  Params& Q = param_;
  declare_param("points_body_ft", p_.points_body_ft, "ft", false,
                "contact points x y z from the cg, body axes (x fwd, y right, z down)");
  Q.spring = declare_param("spring_lbf_per_ft", p_.spring_lbf_per_ft, "lbf/ft", true, "spring rate per point");
  Q.damping = declare_param("damping_lbf_per_fps", p_.damping_lbf_per_fps, "lbf/(ft/s)", true,
                            "damping per point (acts in compression and extension; the force never pulls)");
  Q.braked = declare_param("braked", p_.braked, "1", true, "1 where the wheel brake acts");
  Q.steerable = declare_param("steerable", p_.steerable, "1", true, "1 where the rudder steers the wheel");
  Q.rolling_mu = declare_param("rolling_mu", p_.rolling_mu, "1", true, "rolling friction coefficient");
  Q.side_mu = declare_param("side_mu", p_.side_mu, "1", true, "side (cornering) friction limit");
  Q.ground_alt = declare_param("ground_alt_ft", p_.ground_alt_ft, "ft", true,
                               "altitude of the flat ground (the runway)");
  Q.brake_mu = declare_param("brake_mu", p_.brake_mu, "1", true, "friction added at full brake");
  Q.slip_speed = declare_param("slip_speed_fps", p_.slip_speed_fps, "ft/s", true,
                               "slip speed below which friction is linear in speed");
  Q.side_slip_angle = declare_param("side_slip_angle", p_.side_slip_angle_rad, "rad", true,
                                    "tire slip angle at which the side force reaches side_mu N");
  Q.steering = declare_param("steering_deg_per_rad", p_.steering_deg_per_rad, "deg/rad", true,
                             "steer angle per rad of rudder (+ rudder steers left)");
  Q.max_steer = declare_param("max_steer_deg", p_.max_steer_deg, "deg", true, "steering limit");
  Q.crash_depth = declare_param("crash_depth_ft", p_.crash_depth_ft, "ft", true,
                                "a point deeper than this below the ground is a crash");
  Q.brake_stiffness = declare_param("brake_stiffness_lbf_per_ft", p_.brake_stiffness_lbf_per_ft, "lbf/ft", true,
                                    "fore-aft stiffness of a held braked tire");
  derived_ = declare_cache(1);
}

void GroundContactBlock::on_params_changed(const BlockContext& c) const {
  c.cache(derived_)[0] = std::tan(c.param(param_.side_slip_angle));
}

void GroundContactBlock::calc_direct_outputs(const BlockContext& c) const {
  const Ports& P = port_;
  const Params& Q = param_;
  const double* qin = c.in(P.quat);
  Quaternion4 quat(qin[0], qin[1], qin[2], qin[3]);
  const double qn = quat.norm();
  if (qn > 0) quat /= qn;
  const Eigen::Matrix3d cbn = body_from_ned(quat);  // v_body = cbn v_ned
  const Eigen::Vector3d vel(c.in(P.u)[0], c.in(P.v)[0], c.in(P.w)[0]);
  const Eigen::Vector3d omega(c.in(P.p)[0], c.in(P.q)[0], c.in(P.r)[0]);
  const double down_cg = -c.in(P.alt)[0];
  const double brake = std::clamp(c.in(P.brake)[0], 0.0, 1.0);
  const double steer_limit = c.param(Q.max_steer) * kRadPerDeg;
  const double steer =
      std::clamp(-c.param(Q.steering) * kRadPerDeg * c.in(P.rudder)[0], -steer_limit, steer_limit);
  const double cs = std::cos(steer), ss = std::sin(steer);
  const double* spring = c.params(Q.spring);
  const double* damping = c.params(Q.damping);
  const double* braked = c.params(Q.braked);
  const double* steerable = c.params(Q.steerable);
  const double* rolling_mu = c.params(Q.rolling_mu);
  const double* side_mu = c.params(Q.side_mu);
  const double ground_alt = c.param(Q.ground_alt), brake_mu = c.param(Q.brake_mu);
  const double slip_speed = c.param(Q.slip_speed), crash_depth = c.param(Q.crash_depth);
  const double brake_stiffness = c.param(Q.brake_stiffness);
  const double tan_side_slip = c.cache(derived_)[0];
  double* compression = c.out(P.compression);
  double* normal_out = c.out(P.normal);
  double* roll_speed = c.out(P.roll_speed);
  double* hold_out = c.out(P.hold);
  const double* xd = c.xd();

  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  double wow = 0;
  bool on_ground = false, crashed = false;
  const int n = p_.count();
  for (int i = 0; i < n; ++i) {
    const auto ui = static_cast<size_t>(i);
    const Eigen::Vector3d r(p_.points_body_ft[3 * ui], p_.points_body_ft[3 * ui + 1],
                            p_.points_body_ft[3 * ui + 2]);
    const Eigen::Vector3d r_ned = cbn.transpose() * r;
    const double depth = down_cg + r_ned[2] + ground_alt;
    compression[i] = depth > 0 ? depth : 0.0;
    normal_out[i] = 0;
    roll_speed[i] = 0;
    hold_out[i] = 0;
    if (depth > crash_depth) crashed = true;
    if (depth <= 0) continue;
    on_ground = true;
    const Eigen::Vector3d vp = cbn.transpose() * (vel + omega.cross(r));
    const double normal = std::max(0.0, spring[i] * depth + damping[i] * vp[2]);
    normal_out[i] = normal;
    wow += normal;

    // The wheel's rolling direction on the ground plane.
    const bool steers = steerable[i] != 0;
    const Eigen::Vector3d heading_body(steers ? cs : 1.0, steers ? ss : 0.0, 0.0);
    const Eigen::Vector3d h_ned = cbn.transpose() * heading_body;
    double ex = h_ned[0], ey = h_ned[1];
    const double eh = std::hypot(ex, ey);
    if (eh > 1e-9) {
      ex /= eh;
      ey /= eh;
    } else {  // the wheel points straight up or down: any ground direction will do
      ex = 1;
      ey = 0;
    }
    const double v_roll = vp[0] * ex + vp[1] * ey;
    const double v_side = -vp[0] * ey + vp[1] * ex;  // e_side = (-ey, ex): right of e_roll
    const double mu_roll = rolling_mu[i] + (braked[i] != 0 ? brake_mu * brake : 0.0);
    double f_roll = -mu_roll * normal * sat(v_roll / slip_speed);
    roll_speed[i] = v_roll;
    if (braked[i] != 0 && brake > 0) {  // a held brake: the tire deflects instead of creeping
      const double hold = mu_roll * normal;
      hold_out[i] = hold;
      const double d = xd[1 + i];
      f_roll = std::clamp(-brake_stiffness * d - hold / slip_speed * v_roll, -hold, hold);
    }
    const double side_ref = std::max(std::abs(v_roll) * tan_side_slip, slip_speed);
    double f_side = -side_mu[i] * normal * sat(v_side / side_ref);
    const double limit = std::max(side_mu[i], mu_roll) * normal;
    const double mag = std::hypot(f_roll, f_side);
    if (mag > limit && mag > 0) {
      f_roll *= limit / mag;
      f_side *= limit / mag;
    }
    const Eigen::Vector3d f_ned(f_roll * ex - f_side * ey, f_roll * ey + f_side * ex, -normal);
    const Eigen::Vector3d f_body = cbn * f_ned;
    const Eigen::Vector3d r_contact = r - cbn.col(2) * depth;  // on the ground, straight above the point
    force += f_body;
    moment += r_contact.cross(f_body);
  }
  for (int k = 0; k < 3; ++k) {
    c.out(P.force)[k] = force[k];
    c.out(P.moment)[k] = moment[k];
  }
  c.out(P.on_ground)[0] = on_ground ? 1.0 : 0.0;
  c.out(P.wow)[0] = wow;
  c.out(P.crashed)[0] = (crashed || xd[0] != 0) ? 1.0 : 0.0;
}

void GroundContactBlock::calc_update(const BlockContext& c, double* xd_next) const {
  // Runs after the major evaluation at t_n, whose output already holds
  // max(latch, crashed now) and each point's roll speed and brake hold.
  xd_next[0] = c.out(port_.crashed)[0];
  const double stiffness = c.param(param_.brake_stiffness);
  const double* hold_out = c.out(port_.hold);
  const double* roll_speed = c.out(port_.roll_speed);
  const int n = p_.count();
  for (int i = 0; i < n; ++i) {
    const double hold = hold_out[i];
    // Brake off or wheel in the air: the tire relaxes (also when a live
    // change set the stiffness to nothing: no hold, as before it existed).
    if (hold <= 0 || !(stiffness > 0)) {
      xd_next[1 + i] = 0;
      continue;
    }
    const double limit_ft = hold / stiffness;
    xd_next[1 + i] = std::clamp(c.xd()[1 + i] + roll_speed[i] * dt_s_, -limit_ft, limit_ft);
  }
}

namespace {

double finite(const Config& p, const char* key, double fallback, const char* unit) {
  const double v = p.number(key, fallback, unit);
  if (!std::isfinite(v)) p.fail(key, "a finite number", p.describe(key));
  return v;
}

// n numbers (one per point) or one number for every point; `ok` checks each.
std::vector<double> per_point(const Config& p, const char* key, int n, std::optional<double> fallback,
                              const std::function<bool(double)>& ok, const std::string& expected) {
  const auto un = static_cast<size_t>(n);
  if (!p.has(key)) {
    if (!fallback) p.fail(key, std::to_string(n) + " numbers (one per point): " + expected, "nothing (the key is required)");
    return std::vector<double>(un, *fallback);
  }
  std::vector<double> v = p.numbers(key);
  if (v.size() == 1) v.assign(un, v[0]);
  if (v.size() != un)
    p.fail(key, std::to_string(n) + " numbers (one per row of points_body_ft) or one for all",
           p.describe(key) + " (" + std::to_string(v.size()) + " numbers)");
  for (double x : v)
    if (!std::isfinite(x) || !ok(x)) p.fail(key, expected, p.describe(key));
  return v;
}

std::unique_ptr<Block> make_ground_contact(const std::string& name, const Config& p, const LoadContext&) {
  GroundContactParams g;
  const Eigen::MatrixXd pts = p.matrix("points_body_ft");
  if (pts.cols() != 3 || pts.rows() < 1)
    p.fail("points_body_ft", "rows of [x, y, z] in ft (body axes from the cg), at least one",
           p.describe("points_body_ft"));
  if (!pts.allFinite()) p.fail("points_body_ft", "finite numbers", p.describe("points_body_ft"));
  const int n = static_cast<int>(pts.rows());
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) g.points_body_ft.push_back(pts(i, k));
  auto positive = [](double x) { return x > 0; };
  auto non_negative = [](double x) { return x >= 0; };
  auto flag = [](double x) { return x == 0 || x == 1; };
  g.spring_lbf_per_ft = per_point(p, "spring_lbf_per_ft", n, std::nullopt, positive, "spring rates > 0 lbf/ft");
  g.damping_lbf_per_fps =
      per_point(p, "damping_lbf_per_fps", n, std::nullopt, non_negative, "damping >= 0 lbf/(ft/s)");
  g.braked = per_point(p, "braked", n, 0.0, flag, "0 or 1 per point");
  g.steerable = per_point(p, "steerable", n, 0.0, flag, "0 or 1 per point");
  auto mu = [](double x) { return x >= 0 && x <= 2; };
  g.rolling_mu = per_point(p, "rolling_mu", n, 0.02, mu, "friction coefficients from 0 to 2");
  g.side_mu = per_point(p, "side_mu", n, 0.7, mu, "friction coefficients from 0 to 2");
  g.ground_alt_ft = finite(p, "ground_alt_ft", 0.0, "ft");
  g.brake_mu = finite(p, "brake_mu", 0.4, "");
  if (!(g.brake_mu >= 0 && g.brake_mu <= 2)) p.fail("brake_mu", "a friction coefficient from 0 to 2", p.describe("brake_mu"));
  g.slip_speed_fps = finite(p, "slip_speed_fps", 0.5, "ft/s");
  if (!(g.slip_speed_fps > 0)) p.fail("slip_speed_fps", "a slip speed > 0 ft/s", p.describe("slip_speed_fps"));
  g.side_slip_angle_rad = finite(p, "side_slip_angle", 10 * kRadPerDeg, "rad");
  if (!(g.side_slip_angle_rad > 0 && g.side_slip_angle_rad <= 45 * kRadPerDeg))
    p.fail("side_slip_angle", "a slip angle above 0 and up to 45 deg", p.describe("side_slip_angle"));
  g.steering_deg_per_rad = finite(p, "steering_deg_per_rad", 0.0, "");
  g.max_steer_deg = finite(p, "max_steer_deg", 10.0, "");
  if (!(g.max_steer_deg >= 0 && g.max_steer_deg < 90))
    p.fail("max_steer_deg", "a steering limit from 0 to 90 deg (exclusive)", p.describe("max_steer_deg"));
  g.crash_depth_ft = finite(p, "crash_depth_ft", 1.0, "ft");
  if (!(g.crash_depth_ft > 0)) p.fail("crash_depth_ft", "a depth > 0 ft", p.describe("crash_depth_ft"));
  g.brake_stiffness_lbf_per_ft = finite(p, "brake_stiffness_lbf_per_ft", 20000.0, "lbf/ft");
  if (!(g.brake_stiffness_lbf_per_ft > 0))
    p.fail("brake_stiffness_lbf_per_ft", "a stiffness > 0 lbf/ft", p.describe("brake_stiffness_lbf_per_ft"));
  return std::make_unique<GroundContactBlock>(name, std::move(g));
}

}  // namespace

BlockType ground_contact_block_type() {
  return BlockType{
      "ground_contact", "flight model",
      "landing gear on a flat ground: spring-damper contact points, rolling/side friction, brakes, "
      "nose-wheel steering, crash detection",
      "per point i: delta = -alt + (C^T r_i)_down + ground_alt_ft (depth below the ground)\n"
      "N = max(0, k delta + c vdown_point) when delta > 0\n"
      "F_roll = -(rolling_mu + braked brake_mu brake) N sat(v_roll / slip_speed_fps)\n"
      "held brake (braked, brake > 0), H = (rolling_mu + brake_mu brake) N:\n"
      "  F_roll = clamp(-brake_stiffness d - H v_roll / slip_speed_fps, -H, H), d += v_roll dt, |d| <= H / brake_stiffness\n"
      "F_side = -side_mu N sat(v_side / max(|v_roll| tan(side_slip_angle), slip_speed_fps))\n"
      "sat(x) = clamp(x, -1, 1); |(F_roll, F_side)| <= max(side_mu, mu_roll) N\n"
      "steer = clamp(-steering_deg_per_rad rudder_rad, +-max_steer_deg) on steerable points\n"
      "F_body = C (F_roll e_roll + F_side e_side - N down), M = sum r_contact x F_body\n"
      "crashed_flag latches when delta > crash_depth_ft",
      "points_body_ft = [[6.2, 0, 4.2], [-1.1, -4.3, 4.2], [-1.1, 4.3, 4.2]]\n"
      "spring_lbf_per_ft = [1658, 4671, 4671]\n"
      "damping_lbf_per_fps = [234, 659, 659]\n"
      "braked = [0, 1, 1]\n"
      "steerable = [1, 0, 0]\n"
      "steering_deg_per_rad = 28.6\n",
      make_ground_contact};
}

}  // namespace pheagle
