// Flat earth <-> WGS-84 <-> ECEF and NED <-> DIS attitude, against published
// and hand-derived numbers and round trips.
#include "net/geodesy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pheagle::net {
namespace {

constexpr double kDeg = M_PI / 180.0;

double dms(double d, double m, double s) { return (d + m / 60.0 + s / 3600.0) * kDeg; }

// EPSG Guidance Note 7-2, geographic/geocentric conversions (method 9602),
// worked example on WGS 84: 53 48' 33.820" N, 2 07' 46.380" E, h = 73 m.
TEST(Geodesy, EpsgWorkedExampleToEcef) {
  const Eigen::Vector3d r = geodetic_to_ecef_m({dms(53, 48, 33.820), dms(2, 7, 46.380), 73.0});
  EXPECT_NEAR(r.x(), 3771793.968, 1e-3);
  EXPECT_NEAR(r.y(), 140253.342, 1e-3);
  EXPECT_NEAR(r.z(), 5124304.349, 1e-3);
}

TEST(Geodesy, EpsgWorkedExampleFromEcef) {
  const Geodetic g = ecef_to_geodetic({3771793.968, 140253.342, 5124304.349});
  // 1 mm in position is ~1.6e-10 rad; the published ECEF has mm rounding.
  EXPECT_NEAR(g.lat_rad, dms(53, 48, 33.820), 5e-10);
  EXPECT_NEAR(g.lon_rad, dms(2, 7, 46.380), 5e-10);
  EXPECT_NEAR(g.alt_m, 73.0, 2e-3);
}

TEST(Geodesy, EquatorAndPoleAreTheEllipsoidAxes) {
  const Eigen::Vector3d eq = geodetic_to_ecef_m({0, 0, 0});
  EXPECT_NEAR(eq.x(), 6378137.0, 1e-9);
  EXPECT_NEAR(eq.y(), 0, 1e-9);
  EXPECT_NEAR(eq.z(), 0, 1e-9);
  const Eigen::Vector3d e90 = geodetic_to_ecef_m({0, 90 * kDeg, 100});
  EXPECT_NEAR(e90.y(), 6378237.0, 1e-8);
  // Semi-minor axis b = a (1 - f) = 6356752.314245 m (WGS-84 defining values).
  const Eigen::Vector3d np = geodetic_to_ecef_m({90 * kDeg, 0, 0});
  EXPECT_NEAR(np.z(), 6356752.314245, 1e-6);
  const Geodetic back = ecef_to_geodetic({0, 0, -6356752.314245179 - 50.0});
  EXPECT_NEAR(back.lat_rad, -90 * kDeg, 1e-12);
  EXPECT_NEAR(back.alt_m, 50.0, 1e-8);
}

// The reference's check: NED (2000, 1000, -50) m on the tangent plane at
// 40 N 88 W, 300 m lies 350.39 m above the ellipsoid (the plane's rise
// d^2/2R adds 0.39 m).
TEST(Geodesy, TangentPlanePointRisesAboveTheEllipsoid) {
  const Geodetic origin{40 * kDeg, -88 * kDeg, 300};
  const Geodetic g = ecef_to_geodetic(tangent_plane_ned_m_to_ecef_m(origin, {2000, 1000, -50}));
  EXPECT_NEAR(g.alt_m, 350.39, 0.005);
}

TEST(Geodesy, EcefRoundTripsEverywhereToANanometre) {
  for (double lat = -89.5; lat <= 89.5; lat += 7.3)
    for (double lon = -179.0; lon <= 180.0; lon += 13.7)
      for (double h : {-400.0, 0.0, 1234.5, 20000.0, 400e3}) {
        const Geodetic g{lat * kDeg, lon * kDeg, h};
        const Geodetic back = ecef_to_geodetic(geodetic_to_ecef_m(g));
        EXPECT_NEAR(back.lat_rad, g.lat_rad, 1e-12) << lat << " " << lon << " " << h;
        EXPECT_NEAR(back.lon_rad, g.lon_rad, 1e-12);
        EXPECT_NEAR(back.alt_m, g.alt_m, 1e-8);
      }
}

// Radii of curvature at 45 deg from their closed forms written independently:
// N = a / sqrt(1 - e^2/2), M = a (1 - e^2) / (1 - e^2/2)^1.5.
TEST(Geodesy, RadiiOfCurvatureAt45Degrees) {
  const double e2 = 0.00669437999014;  // WGS-84 first eccentricity squared (NIMA TR8350.2)
  EXPECT_NEAR(prime_vertical_radius_m(45 * kDeg), 6378137.0 / std::sqrt(1 - e2 / 2), 1e-4);
  EXPECT_NEAR(meridian_radius_m(45 * kDeg), 6378137.0 * (1 - e2) / std::pow(1 - e2 / 2, 1.5), 1e-4);
}

// One nautical mile north is one minute of latitude only on a sphere of
// 3437.75 nm; on the ellipsoid at 45 N, 1852 m north is 1852 / M rad.
TEST(Geodesy, FlatEarthNorthAndEastAreArcsOnTheEllipsoid) {
  const FlatEarthOrigin o{45 * kDeg, 10 * kDeg, 100, 0};
  const double north_ft = 1852.0 / kMetersPerFoot;
  const Geodetic n = sim_ned_ft_to_geodetic(o, {north_ft, 0, 0});
  EXPECT_NEAR(n.lat_rad - o.lat_rad, 1852.0 / (6367381.8 + 100), 1e-10);  // M(45) = 6367381.8 m
  EXPECT_NEAR(n.lon_rad, o.lon_rad, 1e-15);
  const Geodetic e = sim_ned_ft_to_geodetic(o, {0, north_ft, -3280.84});
  EXPECT_NEAR((e.lon_rad - o.lon_rad) * (6388838.3 + 100) * std::cos(45 * kDeg), 1852.0, 1e-3);  // N(45)
  EXPECT_NEAR(e.alt_m, 100 + 3280.84 * kMetersPerFoot, 1e-9);
}

TEST(Geodesy, RunwayHeadingTurnsTheSimFrame) {
  // The sim's runway points sim-north (0 deg); the real one 090 true. A point
  // 1000 ft down the sim runway must be 1000 ft east of the threshold.
  const FlatEarthOrigin o = origin_on_runway({37.6 * kDeg, -122.4 * kDeg, 4}, 90 * kDeg, 0);
  const Geodetic g = sim_ned_ft_to_geodetic(o, {1000, 0, 0});
  const FlatEarthOrigin unturned{o.lat_rad, o.lon_rad, o.alt_m, 0};
  const Eigen::Vector3d true_ned_ft = geodetic_to_sim_ned_ft(unturned, g);
  EXPECT_NEAR(true_ned_ft.x(), 0, 1e-6);
  EXPECT_NEAR(true_ned_ft.y(), 1000, 1e-6);
  const Euler321 e = true_ned_euler_from_sim(o, {0.1, 0.2, 0.0});
  EXPECT_NEAR(e.psi_rad, 90 * kDeg, 1e-15);
  EXPECT_NEAR(e.phi_rad, 0.1, 0);
  EXPECT_NEAR(sim_euler_from_true_ned(o, e).psi_rad, 0, 1e-15);
}

TEST(Geodesy, FlatEarthRoundTripsToANanometre) {
  const FlatEarthOrigin o = origin_on_runway({-33.9 * kDeg, 151.2 * kDeg, 6}, 340 * kDeg, 15 * kDeg);
  for (double n = -60000; n <= 60000; n += 7700)
    for (double e = -60000; e <= 60000; e += 9100)
      for (double d : {0.0, -500.0, -35000.0}) {
        const Eigen::Vector3d back = geodetic_to_sim_ned_ft(o, sim_ned_ft_to_geodetic(o, {n, e, d}));
        EXPECT_NEAR(back.x(), n, 1e-9 * 60000);
        EXPECT_NEAR(back.y(), e, 1e-9 * 60000);
        EXPECT_NEAR(back.z(), d, 1e-9);
      }
}

// The reference's check against open-dis-java EulerConversions: yaw 20,
// pitch 10, roll 5 deg at 36.5973 N 121.8731 W.
TEST(Geodesy, DisOrientationMatchesOpenDisJava) {
  const Euler321 dis = dis_orientation_from_ned({5 * kDeg, 10 * kDeg, 20 * kDeg}, 36.5973 * kDeg, -121.8731 * kDeg);
  EXPECT_NEAR(dis.psi_rad, 0.32953, 5e-6);
  EXPECT_NEAR(dis.theta_rad, -1.00936, 5e-6);
  EXPECT_NEAR(dis.phi_rad, -2.51243, 5e-6);
}

// By hand: level, heading east at (0 N, 0 E). Body x points along ECEF +Y,
// body y (south) along -Z, body z (down) along -X: psi = 90, theta = 0,
// phi = -90 deg relative to ECEF.
TEST(Geodesy, DisOrientationByHandAtTheOrigin) {
  const Euler321 dis = dis_orientation_from_ned({0, 0, 90 * kDeg}, 0, 0);
  EXPECT_NEAR(dis.psi_rad, 90 * kDeg, 1e-12);
  EXPECT_NEAR(dis.theta_rad, 0, 1e-12);
  EXPECT_NEAR(dis.phi_rad, -90 * kDeg, 1e-12);
}

TEST(Geodesy, DisOrientationRoundTrips) {
  for (double lat = -80; lat <= 80; lat += 20)
    for (double lon = -170; lon <= 180; lon += 50)
      for (double psi = -170; psi <= 180; psi += 40)
        for (double theta : {-60.0, -5.0, 0.0, 30.0, 80.0})
          for (double phi : {-150.0, -20.0, 0.0, 45.0, 179.0}) {
            const Euler321 ned{phi * kDeg, theta * kDeg, psi * kDeg};
            const Euler321 back = ned_orientation_from_dis(dis_orientation_from_ned(ned, lat * kDeg, lon * kDeg),
                                                           lat * kDeg, lon * kDeg);
            EXPECT_NEAR(std::remainder(back.phi_rad - ned.phi_rad, 2 * M_PI), 0, 1e-9);
            EXPECT_NEAR(back.theta_rad, ned.theta_rad, 1e-9);
            EXPECT_NEAR(std::remainder(back.psi_rad - ned.psi_rad, 2 * M_PI), 0, 1e-9);
          }
}

// By hand: 100 ft/s straight ahead, heading east at (0 N, 0 E), is 30.48 m/s
// along ECEF +Y; climbing at 90 deg pitch at the north pole is ECEF +Z.
TEST(Geodesy, BodyVelocityToEcefByHand) {
  const Eigen::Vector3d v = body_velocity_fps_to_ecef_mps({100, 0, 0}, {0, 0, 90 * kDeg}, 0, 0);
  EXPECT_NEAR(v.x(), 0, 1e-12);
  EXPECT_NEAR(v.y(), 30.48, 1e-12);
  EXPECT_NEAR(v.z(), 0, 1e-12);
  const Eigen::Vector3d up = body_velocity_fps_to_ecef_mps({100, 0, 0}, {0, 90 * kDeg, 0}, 90 * kDeg, 0);
  EXPECT_NEAR(up.z(), 30.48, 1e-12);
  // A sink rate (w > 0, level) at (0 N, 90 E) goes toward the centre: -Y.
  const Eigen::Vector3d down = body_velocity_fps_to_ecef_mps({0, 0, 10}, {0, 0, 0}, 0, 90 * kDeg);
  EXPECT_NEAR(down.y(), -3.048, 1e-12);
}

}  // namespace
}  // namespace pheagle::net
