#include "net/vehicle_conversions.h"

#include <Eigen/Geometry>
#include <cmath>

namespace pheagle::net {
namespace {

Euler321 euler_of(const VehicleSnapshot& s) { return {s.phi_rad, s.theta_rad, s.psi_rad}; }

void set_attitude(VehicleSnapshot& s, const Euler321& e) {
  s.phi_rad = e.phi_rad;
  s.theta_rad = e.theta_rad;
  s.psi_rad = e.psi_rad;
  // Body-from-NED quaternion, scalar first: q = Rz(psi) Ry(theta) Rx(phi) as
  // the NED-to-body frame rotation.
  const Eigen::Quaterniond q = Eigen::AngleAxisd(e.psi_rad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(e.theta_rad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(e.phi_rad, Eigen::Vector3d::UnitX());
  s.q0 = q.w();
  s.q1 = q.x();
  s.q2 = q.y();
  s.q3 = q.z();
}

void set_position(VehicleSnapshot& s, const Eigen::Vector3d& ned_ft) {
  s.north_ft = ned_ft.x();
  s.east_ft = ned_ft.y();
  s.alt_ft = -ned_ft.z();
}

void set_velocity_ned(VehicleSnapshot& s, const Eigen::Vector3d& v_fps) {
  s.vnorth_fps = v_fps.x();
  s.veast_fps = v_fps.y();
  s.vdown_fps = v_fps.z();
}

void set_body_velocity(VehicleSnapshot& s, const Eigen::Vector3d& uvw_fps) {
  s.u_fps = uvw_fps.x();
  s.v_fps = uvw_fps.y();
  s.w_fps = uvw_fps.z();
  s.vt_fps = uvw_fps.norm();
}

void set_body_rates(VehicleSnapshot& s, const Eigen::Vector3d& pqr) {
  s.p_radps = pqr.x();
  s.q_radps = pqr.y();
  s.r_radps = pqr.z();
}

float f(double v) { return static_cast<float>(v); }

}  // namespace

Eigen::Vector3d euler_rates_from_body_rates(const Euler321& e, const Eigen::Vector3d& w) {
  const double sf = std::sin(e.phi_rad), cf = std::cos(e.phi_rad);
  const double ct = std::cos(e.theta_rad), tt = std::tan(e.theta_rad);
  const double qr = w.y() * sf + w.z() * cf;
  return {w.x() + qr * tt, w.y() * cf - w.z() * sf, qr / ct};
}

Eigen::Vector3d body_rates_from_euler_rates(const Euler321& e, const Eigen::Vector3d& d) {
  const double sf = std::sin(e.phi_rad), cf = std::cos(e.phi_rad);
  const double st = std::sin(e.theta_rad), ct = std::cos(e.theta_rad);
  return {d.x() - d.z() * st, d.y() * cf + d.z() * sf * ct, -d.y() * sf + d.z() * cf * ct};
}

FgNetFdm fg_net_fdm_from_vehicle(const FlatEarthOrigin& o, const VehicleSnapshot& s) {
  const Geodetic g = sim_ned_ft_to_geodetic(o, {s.north_ft, s.east_ft, -s.alt_ft});
  const Euler321 e = true_ned_euler_from_sim(o, euler_of(s));
  const Eigen::Vector3d rates = euler_rates_from_body_rates(e, {s.p_radps, s.q_radps, s.r_radps});
  const Eigen::Vector3d v = true_ned_from_sim(o, {s.vnorth_fps, s.veast_fps, s.vdown_fps});
  FgNetFdm m;
  m.longitude_rad = g.lon_rad;
  m.latitude_rad = g.lat_rad;
  m.altitude_m = g.alt_m;
  m.agl_m = -9999.0f;
  m.phi_rad = f(e.phi_rad);
  m.theta_rad = f(e.theta_rad);
  m.psi_rad = f(e.psi_rad);
  m.alpha_rad = f(s.alpha_rad);
  m.beta_rad = f(s.beta_rad);
  m.phidot_radps = f(rates.x());
  m.thetadot_radps = f(rates.y());
  m.psidot_radps = f(rates.z());
  m.vcas_kt = f(std::sqrt(2.0 * std::fmax(s.qbar_psf, 0.0) / kSeaLevelDensity_slugpft3) * kKnotsPerFps);
  m.climb_rate_fps = f(-v.z());
  m.v_north_fps = f(v.x());
  m.v_east_fps = f(v.y());
  m.v_down_fps = f(v.z());
  m.v_body_u_fps = f(s.u_fps);
  m.v_body_v_fps = f(s.v_fps);
  m.v_body_w_fps = f(s.w_fps);
  m.a_y_pilot_fps2 = f(s.ny_g * kStandardGravity_fps2);
  m.a_z_pilot_fps2 = f(-s.nz_g * kStandardGravity_fps2);
  m.visibility_m = 16000.0f;
  return m;
}

VehicleSnapshot vehicle_from_fg_net_fdm(const FlatEarthOrigin& o, const FgNetFdm& m) {
  VehicleSnapshot s;
  set_position(s, geodetic_to_sim_ned_ft(o, {m.latitude_rad, m.longitude_rad, m.altitude_m}));
  const Euler321 true_e{m.phi_rad, m.theta_rad, m.psi_rad};
  set_attitude(s, sim_euler_from_true_ned(o, true_e));
  set_body_rates(s, body_rates_from_euler_rates(true_e, {m.phidot_radps, m.thetadot_radps, m.psidot_radps}));
  set_velocity_ned(s, sim_ned_from_true(o, {m.v_north_fps, m.v_east_fps, m.v_down_fps}));
  set_body_velocity(s, {m.v_body_u_fps, m.v_body_v_fps, m.v_body_w_fps});
  s.alpha_rad = m.alpha_rad;
  s.beta_rad = m.beta_rad;
  s.nz_g = -m.a_z_pilot_fps2 / kStandardGravity_fps2;
  s.ny_g = m.a_y_pilot_fps2 / kStandardGravity_fps2;
  return s;
}

const char* check_dis_identity(const DisIdentity& id) {
  if (id.protocol_version != 6 && id.protocol_version != 7) return "protocol version must be 6 or 7";
  if (id.entity_id.site == 0) return "site 0 is not a valid DIS site number";
  if (id.entity_id.application == 0) return "application 0 is not a valid DIS application number";
  if (id.entity_id.entity == 0 || id.entity_id.entity >= 65534) return "entity must be 1..65533";
  return nullptr;
}

EntityStatePdu entity_state_from_vehicle(const FlatEarthOrigin& o, const VehicleSnapshot& s, const DisIdentity& id,
                                         double seconds_past_hour) {
  const Geodetic g = sim_ned_ft_to_geodetic(o, {s.north_ft, s.east_ft, -s.alt_ft});
  const Eigen::Vector3d r = geodetic_to_ecef_m(g);
  const Euler321 ned = true_ned_euler_from_sim(o, euler_of(s));
  const Euler321 dis = dis_orientation_from_ned(ned, g.lat_rad, g.lon_rad);
  const Eigen::Vector3d v =
      ecef_from_ned(g.lat_rad, g.lon_rad) * true_ned_from_sim(o, {s.vnorth_fps, s.veast_fps, s.vdown_fps}) *
      kMetersPerFoot;
  EntityStatePdu p;
  p.protocol_version = id.protocol_version;
  p.exercise_id = id.exercise_id;
  p.timestamp = dis_timestamp(seconds_past_hour, false);
  p.entity_id = id.entity_id;
  p.force_id = id.force_id;
  p.entity_type = id.entity_type;
  p.velocity_ecef_mps = {f(v.x()), f(v.y()), f(v.z())};
  p.location_ecef_m = {r.x(), r.y(), r.z()};
  p.psi_rad = f(dis.psi_rad);
  p.theta_rad = f(dis.theta_rad);
  p.phi_rad = f(dis.phi_rad);
  p.dr_algorithm = id.dr_algorithm;
  p.dr_angular_velocity_body_radps = {f(s.p_radps), f(s.q_radps), f(s.r_radps)};
  p.marking = id.marking;
  return p;
}

VehicleSnapshot vehicle_from_pose(const FlatEarthOrigin& o, const DeadReckonedPose& pose) {
  VehicleSnapshot s;
  const Geodetic g = ecef_to_geodetic(pose.position_ecef_m);
  set_position(s, geodetic_to_sim_ned_ft(o, g));
  const Euler321 ned = euler_from_body_from_frame(pose.body_from_ecef * ecef_from_ned(g.lat_rad, g.lon_rad));
  set_attitude(s, sim_euler_from_true_ned(o, ned));
  return s;
}

VehicleSnapshot vehicle_from_entity_state(const FlatEarthOrigin& o, const EntityStatePdu& p) {
  const DeadReckoningModel m = dead_reckoning_model(p, 0.0);
  VehicleSnapshot s = vehicle_from_pose(o, {m.position_ecef_m, m.body_from_ecef});
  const Geodetic g = ecef_to_geodetic(m.position_ecef_m);
  const Eigen::Vector3d v_ned_fps =
      ecef_from_ned(g.lat_rad, g.lon_rad).transpose() * m.velocity_ecef_mps / kMetersPerFoot;
  set_velocity_ned(s, sim_ned_from_true(o, v_ned_fps));
  const Eigen::Matrix3d body_from_sim_ned = body_from_frame({s.phi_rad, s.theta_rad, s.psi_rad});
  set_body_velocity(s, body_from_sim_ned * Eigen::Vector3d{s.vnorth_fps, s.veast_fps, s.vdown_fps});
  set_body_rates(s, m.angular_velocity_body_radps);
  return s;
}

}  // namespace pheagle::net
