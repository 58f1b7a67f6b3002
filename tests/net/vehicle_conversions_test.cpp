// PhEagle's state into FGNetFDM and DIS and back: hand-computed cases and
// round trips.
#include "net/vehicle_conversions.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pheagle::net {
namespace {

constexpr double kDeg = M_PI / 180.0;

// KSFO 28R threshold, roughly; the sim runway (heading 0) laid on 298 true.
const FlatEarthOrigin kOrigin = origin_on_runway({37.6117 * kDeg, -122.3583 * kDeg, 4.0}, 298 * kDeg, 0.0);

VehicleSnapshot banked_climb() {
  VehicleSnapshot s;
  s.time_s = 12.5;
  s.north_ft = 5000;
  s.east_ft = -1200;
  s.alt_ft = 1500;
  s.phi_rad = 30 * kDeg;
  s.theta_rad = 5 * kDeg;
  s.psi_rad = 20 * kDeg;
  s.u_fps = 175;
  s.v_fps = 2;
  s.w_fps = 15;
  s.p_radps = 0.05;
  s.q_radps = 0.03;
  s.r_radps = 0.1;
  const Eigen::Vector3d v_ned = body_from_frame({s.phi_rad, s.theta_rad, s.psi_rad}).transpose() *
                                Eigen::Vector3d{s.u_fps, s.v_fps, s.w_fps};
  s.vnorth_fps = v_ned.x();
  s.veast_fps = v_ned.y();
  s.vdown_fps = v_ned.z();
  s.vt_fps = std::sqrt(175.0 * 175 + 4 + 225);
  s.alpha_rad = std::atan2(15.0, 175.0);
  s.qbar_psf = 36.4;
  s.nz_g = 1.15;
  return s;
}

// By hand: phi = 0, theta = 0 -> Euler rates = body rates; phi = 90 deg ->
// thetadot = -r, psidot = q.
TEST(VehicleConversions, EulerRatesByHand) {
  const Eigen::Vector3d level = euler_rates_from_body_rates({0, 0, 1.0}, {0.1, 0.2, 0.3});
  EXPECT_NEAR((level - Eigen::Vector3d{0.1, 0.2, 0.3}).norm(), 0, 1e-15);
  const Eigen::Vector3d knife = euler_rates_from_body_rates({90 * kDeg, 0, 0}, {0.1, 0.2, 0.3});
  EXPECT_NEAR(knife.x(), 0.1, 1e-15);
  EXPECT_NEAR(knife.y(), -0.3, 1e-15);
  EXPECT_NEAR(knife.z(), 0.2, 1e-15);
  const Euler321 e{0.4, -0.3, 2.0};
  const Eigen::Vector3d w{0.3, -0.2, 0.1};
  EXPECT_NEAR((body_rates_from_euler_rates(e, euler_rates_from_body_rates(e, w)) - w).norm(), 0, 1e-15);
}

TEST(VehicleConversions, FlightGearPacketByHand) {
  // Straight and level 1000 ft down the sim runway at 200 ft/s: on the real
  // runway that is 1000 ft along 298 true.
  VehicleSnapshot s;
  s.north_ft = 1000;
  s.alt_ft = 500;
  s.vnorth_fps = 200;
  s.u_fps = 200;
  s.qbar_psf = 0.5 * 0.0023769 * 200 * 200;  // sea-level density: EAS = 200 ft/s
  const FgNetFdm m = fg_net_fdm_from_vehicle(kOrigin, s);
  const double n_m = 304.8 * std::cos(298 * kDeg), e_m = 304.8 * std::sin(298 * kDeg);
  EXPECT_NEAR(m.latitude_rad - kOrigin.lat_rad, n_m / (meridian_radius_m(kOrigin.lat_rad) + 4.0), 1e-12);
  EXPECT_NEAR((m.longitude_rad - kOrigin.lon_rad) * (prime_vertical_radius_m(kOrigin.lat_rad) + 4.0) *
                  std::cos(kOrigin.lat_rad),
              e_m, 1e-6);
  EXPECT_NEAR(m.altitude_m, 4.0 + 152.4, 1e-9);
  EXPECT_NEAR(m.psi_rad, std::remainder(298 * kDeg, 2 * M_PI), 1e-6);
  EXPECT_NEAR(m.v_north_fps, 200 * std::cos(298 * kDeg), 1e-4);
  EXPECT_NEAR(m.v_east_fps, 200 * std::sin(298 * kDeg), 1e-4);
  EXPECT_NEAR(m.vcas_kt, 200 * 0.592484, 1e-3);  // 1 ft/s = 0.592484 kt
  EXPECT_EQ(m.agl_m, -9999.0f);
}

TEST(VehicleConversions, FlightGearRoundTrip) {
  const VehicleSnapshot s = banked_climb();
  const VehicleSnapshot b = vehicle_from_fg_net_fdm(kOrigin, fg_net_fdm_from_vehicle(kOrigin, s));
  EXPECT_NEAR(b.north_ft, s.north_ft, 1e-6);
  EXPECT_NEAR(b.east_ft, s.east_ft, 1e-6);
  EXPECT_NEAR(b.alt_ft, s.alt_ft, 1e-9);
  EXPECT_NEAR(b.phi_rad, s.phi_rad, 1e-6);  // float32 on the wire
  EXPECT_NEAR(b.theta_rad, s.theta_rad, 1e-6);
  EXPECT_NEAR(b.psi_rad, s.psi_rad, 1e-6);
  EXPECT_NEAR(b.p_radps, s.p_radps, 1e-6);
  EXPECT_NEAR(b.q_radps, s.q_radps, 1e-6);
  EXPECT_NEAR(b.r_radps, s.r_radps, 1e-6);
  EXPECT_NEAR(b.vnorth_fps, s.vnorth_fps, 1e-4);
  EXPECT_NEAR(b.vdown_fps, s.vdown_fps, 1e-4);
  EXPECT_NEAR(b.vt_fps, s.vt_fps, 1e-4);
  EXPECT_NEAR(b.nz_g, s.nz_g, 1e-6);
  // The quaternion agrees with the Euler angles (kinematics.cpp's formula).
  const double phi = std::atan2(2 * (b.q0 * b.q1 + b.q2 * b.q3), 1 - 2 * (b.q1 * b.q1 + b.q2 * b.q2));
  const double psi = std::atan2(2 * (b.q0 * b.q3 + b.q1 * b.q2), 1 - 2 * (b.q2 * b.q2 + b.q3 * b.q3));
  EXPECT_NEAR(phi, b.phi_rad, 1e-12);
  EXPECT_NEAR(psi, b.psi_rad, 1e-12);
}

TEST(VehicleConversions, DisRoundTripThroughTheWire) {
  const VehicleSnapshot s = banked_climb();
  DisIdentity id;
  id.entity_id = {5, 6, 7};
  id.marking = dis_marking("PHEAGLE");
  ASSERT_EQ(check_dis_identity(id), nullptr);
  const EntityStatePdu p = entity_state_from_vehicle(kOrigin, s, id, 600.0);
  std::array<std::byte, kEntityStatePduBytes> buf{};
  ASSERT_EQ(encode_entity_state(p, buf), kEntityStatePduBytes);
  EntityStatePdu q;
  ASSERT_EQ(decode_entity_state(buf, q), DisDecode::ok);
  EXPECT_EQ(q.entity_id, id.entity_id);
  const VehicleSnapshot b = vehicle_from_entity_state(kOrigin, q);
  EXPECT_NEAR(b.north_ft, s.north_ft, 1e-5);
  EXPECT_NEAR(b.east_ft, s.east_ft, 1e-5);
  EXPECT_NEAR(b.alt_ft, s.alt_ft, 1e-5);
  EXPECT_NEAR(b.phi_rad, s.phi_rad, 2e-6);
  EXPECT_NEAR(b.theta_rad, s.theta_rad, 2e-6);
  EXPECT_NEAR(b.psi_rad, s.psi_rad, 2e-6);
  EXPECT_NEAR(b.vnorth_fps, s.vnorth_fps, 1e-4);
  EXPECT_NEAR(b.veast_fps, s.veast_fps, 1e-4);
  EXPECT_NEAR(b.vdown_fps, s.vdown_fps, 1e-4);
  EXPECT_NEAR(b.u_fps, s.u_fps, 1e-3);
  EXPECT_NEAR(b.w_fps, s.w_fps, 1e-3);
  EXPECT_NEAR(b.r_radps, s.r_radps, 1e-7);
  // The ECEF velocity is the NED velocity rotated (its length is kept).
  const Eigen::Vector3d v{q.velocity_ecef_mps[0], q.velocity_ecef_mps[1], q.velocity_ecef_mps[2]};
  EXPECT_NEAR(v.norm(), s.vt_fps * kMetersPerFoot, 1e-4);
}

// Dead reckoning the other aircraft 2 s on at FPW moves it 2 s along its
// velocity: a straight ECEF line, which in the curvilinear sim frame is
// 500 ft north rising by d^2 / 2M above the origin's height (flying
// true north from the origin, so M is the radius in that direction).
TEST(VehicleConversions, DeadReckonedOtherAircraftInTheSimFrame) {
  const FlatEarthOrigin o{kOrigin.lat_rad, kOrigin.lon_rad, kOrigin.alt_m, 0.0};
  VehicleSnapshot s;
  s.vnorth_fps = 250;
  s.u_fps = 250;
  DisIdentity id;
  id.dr_algorithm = DeadReckoning::fpw;
  const EntityStatePdu p = entity_state_from_vehicle(o, s, id, 0.0);
  const VehicleSnapshot later = vehicle_from_pose(o, dead_reckon(dead_reckoning_model(p, 10.0), 12.0));
  const double m_ft = (meridian_radius_m(o.lat_rad) + o.alt_m) / kMetersPerFoot;
  EXPECT_NEAR(later.north_ft, 500, 1e-4);  // float32 velocity: ~1e-5 ft
  EXPECT_NEAR(later.east_ft, 0, 1e-4);
  EXPECT_NEAR(later.alt_ft, 500.0 * 500 / (2 * m_ft), 1e-4);
  EXPECT_NEAR(later.psi_rad, 0, 1e-6);
  // The curvature shows as the nose up by d / M relative to the local
  // horizon: the straight line climbs away from the curved surface.
  EXPECT_NEAR(later.theta_rad, 500 / m_ft, 1e-7);
}

TEST(VehicleConversions, InvalidDisIdentitiesAreNamed) {
  DisIdentity id;
  id.entity_id.site = 0;
  EXPECT_STREQ(check_dis_identity(id), "site 0 is not a valid DIS site number");
  id.entity_id.site = 1;
  id.entity_id.entity = 65535;
  EXPECT_STREQ(check_dis_identity(id), "entity must be 1..65533");
  id.entity_id.entity = 1;
  id.protocol_version = 5;
  EXPECT_STREQ(check_dis_identity(id), "protocol version must be 6 or 7");
}

}  // namespace
}  // namespace pheagle::net
