#include "net/geodesy.h"

#include <cmath>

namespace pheagle::net {

FlatEarthOrigin origin_on_runway(Geodetic threshold, double runway_true_heading_rad,
                                 double runway_sim_heading_rad) {
  return {threshold.lat_rad, threshold.lon_rad, threshold.alt_m,
          runway_true_heading_rad - runway_sim_heading_rad};
}

double prime_vertical_radius_m(double lat_rad) {
  const double s = std::sin(lat_rad);
  return wgs84::a_m / std::sqrt(1.0 - wgs84::e2 * s * s);
}

double meridian_radius_m(double lat_rad) {
  const double s = std::sin(lat_rad);
  const double w2 = 1.0 - wgs84::e2 * s * s;
  return wgs84::a_m * (1.0 - wgs84::e2) / (w2 * std::sqrt(w2));
}

Eigen::Vector3d geodetic_to_ecef_m(const Geodetic& g) {
  const double n = prime_vertical_radius_m(g.lat_rad);
  const double cl = std::cos(g.lat_rad);
  return {(n + g.alt_m) * cl * std::cos(g.lon_rad), (n + g.alt_m) * cl * std::sin(g.lon_rad),
          (n * (1.0 - wgs84::e2) + g.alt_m) * std::sin(g.lat_rad)};
}

Geodetic ecef_to_geodetic(const Eigen::Vector3d& r) {
  const double p = std::hypot(r.x(), r.y());
  Geodetic g;
  g.lon_rad = std::atan2(r.y(), r.x());
  // Fixed point lat = atan2(z + e^2 N sin(lat), p); it contracts by ~e^2 per
  // round near the surface, so a handful of rounds reach double precision.
  double lat = std::atan2(r.z(), p * (1.0 - wgs84::e2));
  for (int i = 0; i < 8; ++i) {
    const double next = std::atan2(r.z() + wgs84::e2 * prime_vertical_radius_m(lat) * std::sin(lat), p);
    const bool converged = std::abs(next - lat) < 1e-15;
    lat = next;
    if (converged) break;
  }
  g.lat_rad = lat;
  // Valid at the poles too (no division by cos(lat)).
  const double s = std::sin(lat);
  g.alt_m = p * std::cos(lat) + r.z() * s - wgs84::a_m * std::sqrt(1.0 - wgs84::e2 * s * s);
  return g;
}

Eigen::Matrix3d ecef_from_ned(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d r;
  r << -sl * co, -so, -cl * co,
       -sl * so,  co, -cl * so,
             cl, 0.0,      -sl;
  return r;
}

namespace {
Eigen::Vector3d turn_about_down(double angle_rad, const Eigen::Vector3d& v) {
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}
}  // namespace

Eigen::Vector3d true_ned_from_sim(const FlatEarthOrigin& o, const Eigen::Vector3d& v_sim) {
  return turn_about_down(o.sim_north_true_heading_rad, v_sim);
}

Eigen::Vector3d sim_ned_from_true(const FlatEarthOrigin& o, const Eigen::Vector3d& v_true) {
  return turn_about_down(-o.sim_north_true_heading_rad, v_true);
}

Geodetic sim_ned_ft_to_geodetic(const FlatEarthOrigin& o, const Eigen::Vector3d& ned_ft) {
  const Eigen::Vector3d ned_m = true_ned_from_sim(o, ned_ft) * kMetersPerFoot;
  return {o.lat_rad + ned_m.x() / (meridian_radius_m(o.lat_rad) + o.alt_m),
          o.lon_rad + ned_m.y() / ((prime_vertical_radius_m(o.lat_rad) + o.alt_m) * std::cos(o.lat_rad)),
          o.alt_m - ned_m.z()};
}

Eigen::Vector3d geodetic_to_sim_ned_ft(const FlatEarthOrigin& o, const Geodetic& g) {
  const Eigen::Vector3d ned_m{
      (g.lat_rad - o.lat_rad) * (meridian_radius_m(o.lat_rad) + o.alt_m),
      (g.lon_rad - o.lon_rad) * (prime_vertical_radius_m(o.lat_rad) + o.alt_m) * std::cos(o.lat_rad),
      o.alt_m - g.alt_m};
  return sim_ned_from_true(o, ned_m / kMetersPerFoot);
}

Eigen::Vector3d tangent_plane_ned_m_to_ecef_m(const Geodetic& origin, const Eigen::Vector3d& ned_m) {
  return geodetic_to_ecef_m(origin) + ecef_from_ned(origin.lat_rad, origin.lon_rad) * ned_m;
}

Eigen::Matrix3d body_from_frame(const Euler321& e) {
  const double cf = std::cos(e.phi_rad), sf = std::sin(e.phi_rad);
  const double ct = std::cos(e.theta_rad), st = std::sin(e.theta_rad);
  const double cp = std::cos(e.psi_rad), sp = std::sin(e.psi_rad);
  Eigen::Matrix3d c;
  c << ct * cp, ct * sp, -st,
       sf * st * cp - cf * sp, sf * st * sp + cf * cp, sf * ct,
       cf * st * cp + sf * sp, cf * st * sp - sf * cp, cf * ct;
  return c;
}

Euler321 euler_from_body_from_frame(const Eigen::Matrix3d& c) {
  // Clamp: rounding can put |C13| a hair above 1 at +-90 deg pitch.
  const double s = std::fmax(-1.0, std::fmin(1.0, c(0, 2)));
  return {std::atan2(c(1, 2), c(2, 2)), -std::asin(s), std::atan2(c(0, 1), c(0, 0))};
}

Euler321 dis_orientation_from_ned(const Euler321& ned, double lat_rad, double lon_rad) {
  // C_bE = C_bN C_NE, C_NE = R_EN^T.
  return euler_from_body_from_frame(body_from_frame(ned) * ecef_from_ned(lat_rad, lon_rad).transpose());
}

Euler321 ned_orientation_from_dis(const Euler321& dis, double lat_rad, double lon_rad) {
  return euler_from_body_from_frame(body_from_frame(dis) * ecef_from_ned(lat_rad, lon_rad));
}

Euler321 true_ned_euler_from_sim(const FlatEarthOrigin& o, const Euler321& sim) {
  return {sim.phi_rad, sim.theta_rad, std::remainder(sim.psi_rad + o.sim_north_true_heading_rad, 2 * M_PI)};
}

Euler321 sim_euler_from_true_ned(const FlatEarthOrigin& o, const Euler321& ned) {
  return {ned.phi_rad, ned.theta_rad, std::remainder(ned.psi_rad - o.sim_north_true_heading_rad, 2 * M_PI)};
}

Eigen::Vector3d body_velocity_fps_to_ecef_mps(const Eigen::Vector3d& uvw_fps, const Euler321& ned,
                                               double lat_rad, double lon_rad) {
  return ecef_from_ned(lat_rad, lon_rad) * (body_from_frame(ned).transpose() * uvw_fps) * kMetersPerFoot;
}

}  // namespace pheagle::net
