#pragma once
// Where PhEagle's flat earth is on the real one. The simulation flies in a
// flat-earth NED frame in feet about the runway threshold; FlightGear wants
// WGS-84 latitude, longitude and altitude, DIS wants ECEF metres and an
// orientation relative to ECEF. Formulas: /work/shared/reference
// protocols-and-peers.md section 4.3.
//
// Frames
//   sim NED  north_ft, east_ft, down_ft about the origin; its "north" axis
//            may be rotated from true north (sim_north_true_heading_rad), so
//            the sim's runway can be laid on a real runway of any heading.
//   true NED local north-east-down at the origin, metres.
//   geodetic WGS-84 latitude, longitude (rad), height above the ellipsoid (m).
//   ECEF     X through (0 N, 0 E), Y through (0 N, 90 E), Z through the north
//            pole, metres.
//
// Flat earth to geodetic is curvilinear (lat = lat0 + n/(M+h0),
// lon = lon0 + e/((N+h0) cos lat0), h = h0 - d): the image generator's
// terrain stays under the wheels, which a tangent plane would not (it rises
// d^2/2R, 7.8 m at 10 km).
#include <Eigen/Core>

namespace pheagle::net {

namespace wgs84 {
inline constexpr double a_m = 6378137.0;
inline constexpr double f = 1.0 / 298.257223563;
inline constexpr double e2 = f * (2.0 - f);
}  // namespace wgs84

inline constexpr double kMetersPerFoot = 0.3048;

struct Geodetic {
  double lat_rad = 0, lon_rad = 0, alt_m = 0;
};

// The flat earth's origin. sim_north_true_heading_rad: the true heading of
// the simulation's north axis (0 when the sim's north is true north).
struct FlatEarthOrigin {
  double lat_rad = 0, lon_rad = 0, alt_m = 0;
  double sim_north_true_heading_rad = 0;
};

// The origin that lays the sim's runway (threshold at the sim origin, heading
// runway_sim_heading_rad in the sim frame) on a real runway whose threshold is
// at (lat, lon, alt) and whose true heading is runway_true_heading_rad.
FlatEarthOrigin origin_on_runway(Geodetic threshold, double runway_true_heading_rad,
                                 double runway_sim_heading_rad);

// Radii of curvature: N (prime vertical) and M (meridian), m.
double prime_vertical_radius_m(double lat_rad);
double meridian_radius_m(double lat_rad);

Eigen::Vector3d geodetic_to_ecef_m(const Geodetic& g);
// Fixed-point iteration on latitude; round trips with geodetic_to_ecef_m to
// 1e-12 rad and 1e-8 m from -400 m to 400 km (tests/net/geodesy_test.cpp).
Geodetic ecef_to_geodetic(const Eigen::Vector3d& ecef_m);

// R_EN: columns are the local north, east and down unit vectors in ECEF, so
// v_ECEF = R_EN v_NED.
Eigen::Matrix3d ecef_from_ned(double lat_rad, double lon_rad);

// A sim-frame NED vector (any unit) into true NED (same unit).
Eigen::Vector3d true_ned_from_sim(const FlatEarthOrigin& o, const Eigen::Vector3d& v_sim);
Eigen::Vector3d sim_ned_from_true(const FlatEarthOrigin& o, const Eigen::Vector3d& v_true);

Geodetic sim_ned_ft_to_geodetic(const FlatEarthOrigin& o, const Eigen::Vector3d& ned_ft);
Eigen::Vector3d geodetic_to_sim_ned_ft(const FlatEarthOrigin& o, const Geodetic& g);

// A tangent-plane point (a rigid rotation about the origin, no curvature):
// the DIS tutorial's formula, kept for comparison with other simulators.
Eigen::Vector3d tangent_plane_ned_m_to_ecef_m(const Geodetic& origin, const Eigen::Vector3d& ned_m);

// --- Attitude ---------------------------------------------------------------
// 3-2-1 Euler angles of the body relative to some frame F: C_bF =
// R_x(phi) R_y(theta) R_z(psi) maps F-frame vectors into body axes.
struct Euler321 {
  double phi_rad = 0, theta_rad = 0, psi_rad = 0;
};
Eigen::Matrix3d body_from_frame(const Euler321& e);
// theta = -asin(C13), psi = atan2(C12, C11), phi = atan2(C23, C33).
Euler321 euler_from_body_from_frame(const Eigen::Matrix3d& c_bf);

// NED Euler angles at (lat, lon) -> DIS orientation (the same 3-2-1
// sequence, psi then theta then phi, relative to ECEF; IEEE 1278.1).
Euler321 dis_orientation_from_ned(const Euler321& ned, double lat_rad, double lon_rad);
Euler321 ned_orientation_from_dis(const Euler321& dis, double lat_rad, double lon_rad);

// Sim-frame Euler angles to true-NED Euler angles (psi turned by the origin's
// rotation) and back.
Euler321 true_ned_euler_from_sim(const FlatEarthOrigin& o, const Euler321& sim);
Euler321 sim_euler_from_true_ned(const FlatEarthOrigin& o, const Euler321& ned);

// Body-axis velocity (ft/s) to ECEF velocity (m/s) at (lat, lon), with the
// true-NED attitude: v_E = R_EN C_bN^T v_b.
Eigen::Vector3d body_velocity_fps_to_ecef_mps(const Eigen::Vector3d& uvw_fps, const Euler321& ned,
                                               double lat_rad, double lon_rad);

}  // namespace pheagle::net
