#include "net/dead_reckoning.h"

#include <cmath>

namespace pheagle::net {
namespace {

Eigen::Vector3d to_vector(const std::array<float, 3>& v) { return {v[0], v[1], v[2]}; }

bool rotates(DeadReckoning a) { return a == DeadReckoning::rpw || a == DeadReckoning::rvw; }
bool accelerates(DeadReckoning a) { return a == DeadReckoning::rvw || a == DeadReckoning::fvw; }

}  // namespace

DeadReckoningModel dead_reckoning_model(const EntityStatePdu& pdu, double time_s) {
  DeadReckoningModel m;
  m.algorithm = pdu.dr_algorithm;
  m.time_s = time_s;
  m.position_ecef_m = {pdu.location_ecef_m[0], pdu.location_ecef_m[1], pdu.location_ecef_m[2]};
  m.velocity_ecef_mps = to_vector(pdu.velocity_ecef_mps);
  m.acceleration_ecef_mps2 = to_vector(pdu.dr_acceleration_ecef_mps2);
  m.body_from_ecef = body_from_frame({pdu.phi_rad, pdu.theta_rad, pdu.psi_rad});
  m.angular_velocity_body_radps = to_vector(pdu.dr_angular_velocity_body_radps);
  return m;
}

Eigen::Matrix3d body_rotation_over(const Eigen::Vector3d& w, double dt_s) {
  const double rate = w.norm();
  if (rate * dt_s < 1e-12) return Eigen::Matrix3d::Identity();
  const Eigen::Vector3d k = w / rate;
  const double t = rate * dt_s;
  Eigen::Matrix3d k_cross;
  k_cross << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return std::cos(t) * Eigen::Matrix3d::Identity() + (1 - std::cos(t)) * k * k.transpose() - std::sin(t) * k_cross;
}

DeadReckonedPose dead_reckon(const DeadReckoningModel& m, double time_s) {
  const double dt = time_s - m.time_s;
  DeadReckonedPose pose{m.position_ecef_m, m.body_from_ecef};
  if (m.algorithm == DeadReckoning::static_) return pose;
  pose.position_ecef_m += m.velocity_ecef_mps * dt;
  if (accelerates(m.algorithm)) pose.position_ecef_m += 0.5 * m.acceleration_ecef_mps2 * dt * dt;
  if (rotates(m.algorithm)) pose.body_from_ecef = body_rotation_over(m.angular_velocity_body_radps, dt) * m.body_from_ecef;
  return pose;
}

double attitude_difference_rad(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = 0.5 * ((a * b.transpose()).trace() - 1.0);
  return std::acos(std::fmax(-1.0, std::fmin(1.0, c)));
}

DisSendPolicy::Reason DisSendPolicy::due(double time_s, const Eigen::Vector3d& position_ecef_m,
                                         const Eigen::Matrix3d& body_from_ecef) const {
  if (!has_sent_) return Reason::first;
  const DeadReckonedPose dr = dead_reckon(last_, time_s);
  if ((dr.position_ecef_m - position_ecef_m).norm() > thresholds_.position_m) return Reason::position;
  if (attitude_difference_rad(dr.body_from_ecef, body_from_ecef) > thresholds_.orientation_rad)
    return Reason::orientation;
  if (time_s - last_.time_s >= thresholds_.heartbeat_s) return Reason::heartbeat;
  return Reason::none;
}

}  // namespace pheagle::net
