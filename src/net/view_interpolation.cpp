#include "net/view_interpolation.h"

#include <Eigen/Geometry>
#include <cmath>

namespace pheagle::net {
namespace {

double lerp(double a, double b, double u) { return a + u * (b - a); }

double lerp_angle(double a, double b, double u) {
  return std::remainder(a + u * std::remainder(b - a, 2 * M_PI), 2 * M_PI);
}

// qa (qa^-1 qb)^u, the shorter way (q and -q are the same attitude).
Eigen::Quaterniond along_great_circle(const Eigen::Quaterniond& qa, Eigen::Quaterniond qb, double u) {
  if (qa.dot(qb) < 0) qb.coeffs() = -qb.coeffs();
  const Eigen::AngleAxisd delta(qa.conjugate() * qb);
  return (qa * Eigen::AngleAxisd(u * delta.angle(), delta.axis())).normalized();
}

}  // namespace

ViewState state_at_display_time(const VehicleSnapshot& a, const VehicleSnapshot& b, double t) {
  const double step = b.time_s - a.time_s;
  if (!(step > 0)) return {b, ViewMode::held};
  double u = (t - a.time_s) / step;
  ViewMode mode = ViewMode::interpolated;
  if (u < 0) return {a, ViewMode::held};
  if (u > 2) {
    u = 2;
    mode = ViewMode::held;
  } else if (u > 1) {
    mode = ViewMode::extrapolated;
  }
  VehicleSnapshot s = b;  // flags and executive health from the newest
  s.time_s = a.time_s + u * step;
  for (auto f : {&VehicleSnapshot::north_ft, &VehicleSnapshot::east_ft, &VehicleSnapshot::alt_ft,
                 &VehicleSnapshot::theta_rad, &VehicleSnapshot::u_fps, &VehicleSnapshot::v_fps,
                 &VehicleSnapshot::w_fps, &VehicleSnapshot::p_radps, &VehicleSnapshot::q_radps,
                 &VehicleSnapshot::r_radps, &VehicleSnapshot::vnorth_fps, &VehicleSnapshot::veast_fps,
                 &VehicleSnapshot::vdown_fps, &VehicleSnapshot::vt_fps, &VehicleSnapshot::alpha_rad,
                 &VehicleSnapshot::beta_rad, &VehicleSnapshot::qbar_psf, &VehicleSnapshot::mach,
                 &VehicleSnapshot::nz_g, &VehicleSnapshot::ny_g, &VehicleSnapshot::elevator_rad,
                 &VehicleSnapshot::aileron_rad, &VehicleSnapshot::rudder_rad, &VehicleSnapshot::throttle})
    s.*f = lerp(a.*f, b.*f, u);
  s.phi_rad = lerp_angle(a.phi_rad, b.phi_rad, u);
  s.psi_rad = lerp_angle(a.psi_rad, b.psi_rad, u);
  const Eigen::Quaterniond q = along_great_circle({a.q0, a.q1, a.q2, a.q3}, {b.q0, b.q1, b.q2, b.q3}, u);
  s.q0 = q.w();
  s.q1 = q.x();
  s.q2 = q.y();
  s.q3 = q.z();
  return {s, mode};
}

}  // namespace pheagle::net
