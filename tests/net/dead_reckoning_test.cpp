// Dead reckoning against closed forms and an independent integration of
// C' = -[w x] C, and the send rule's thresholds and heartbeat.
#include "net/dead_reckoning.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pheagle::net {
namespace {

constexpr double kDeg = M_PI / 180.0;

DeadReckoningModel moving(DeadReckoning a) {
  DeadReckoningModel m;
  m.algorithm = a;
  m.time_s = 10.0;
  m.position_ecef_m = {4e6, 1e6, 4.8e6};
  m.velocity_ecef_mps = {50, -20, 5};
  m.acceleration_ecef_mps2 = {1, 2, -3};
  m.body_from_ecef = body_from_frame({10 * kDeg, 20 * kDeg, 30 * kDeg});
  m.angular_velocity_body_radps = {0.1, -0.2, 0.3};
  return m;
}

TEST(DeadReckoning, StaticAndFpwMoveAsTheirFormulas) {
  const DeadReckonedPose s = dead_reckon(moving(DeadReckoning::static_), 13.0);
  EXPECT_EQ(s.position_ecef_m, moving(DeadReckoning::static_).position_ecef_m);
  const DeadReckoningModel m = moving(DeadReckoning::fpw);
  const DeadReckonedPose f = dead_reckon(m, 13.0);  // dt = 3 s
  EXPECT_NEAR(f.position_ecef_m.x(), 4e6 + 150, 1e-6);
  EXPECT_NEAR(f.position_ecef_m.y(), 1e6 - 60, 1e-6);
  EXPECT_NEAR(f.position_ecef_m.z(), 4.8e6 + 15, 1e-6);
  EXPECT_TRUE(f.body_from_ecef.isApprox(m.body_from_ecef, 0));
}

TEST(DeadReckoning, RvwAddsHalfATSquaredAndTurns) {
  const DeadReckoningModel m = moving(DeadReckoning::rvw);
  const DeadReckonedPose r = dead_reckon(m, 12.0);  // dt = 2 s
  EXPECT_NEAR(r.position_ecef_m.x(), 4e6 + 100 + 2, 1e-6);
  EXPECT_NEAR(r.position_ecef_m.y(), 1e6 - 40 + 4, 1e-6);
  EXPECT_NEAR(r.position_ecef_m.z(), 4.8e6 + 10 - 6, 1e-6);
  // Independent: integrate C' = -[w x] C with RK4 in 2000 steps.
  Eigen::Matrix3d c = m.body_from_ecef;
  Eigen::Matrix3d wx;
  const Eigen::Vector3d w = m.angular_velocity_body_radps;
  wx << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  const double h = 2.0 / 2000;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Matrix3d k1 = -wx * c, k2 = -wx * (c + h / 2 * k1), k3 = -wx * (c + h / 2 * k2),
                          k4 = -wx * (c + h * k3);
    c += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((r.body_from_ecef - c).cwiseAbs().maxCoeff(), 1e-12);
}

// By hand: level relative to ECEF (theta = phi = 0), turning about body z at
// r: psi grows as r t.
TEST(DeadReckoning, YawRateTurnsPsiLinearly) {
  DeadReckoningModel m;
  m.algorithm = DeadReckoning::rpw;
  m.body_from_ecef = body_from_frame({0, 0, 20 * kDeg});
  m.angular_velocity_body_radps = {0, 0, 5 * kDeg};
  const Euler321 e = euler_from_body_from_frame(dead_reckon(m, 4.0).body_from_ecef);
  EXPECT_NEAR(e.psi_rad, 40 * kDeg, 1e-12);
  EXPECT_NEAR(e.theta_rad, 0, 1e-12);
  EXPECT_NEAR(e.phi_rad, 0, 1e-12);
  EXPECT_NEAR(attitude_difference_rad(m.body_from_ecef, dead_reckon(m, 4.0).body_from_ecef), 20 * kDeg, 1e-9);
}

TEST(DeadReckoning, ModelFromAPduTakesItsFields) {
  EntityStatePdu p;
  p.dr_algorithm = DeadReckoning::rvw;
  p.location_ecef_m = {1, 2, 3};
  p.velocity_ecef_mps = {4, 5, 6};
  p.psi_rad = 0.25f;
  const DeadReckoningModel m = dead_reckoning_model(p, 7.0);
  EXPECT_EQ(m.time_s, 7.0);
  EXPECT_EQ(m.velocity_ecef_mps.y(), 5);
  EXPECT_NEAR(euler_from_body_from_frame(m.body_from_ecef).psi_rad, 0.25, 1e-7);
}

// A sender flying a constant acceleration a, announced as FPW (no
// acceleration term), is off by a t^2 / 2: the 1 m threshold trips at
// t = sqrt(2 / a).
TEST(DisSendPolicy, PositionThresholdTripsWhenTheExtrapolationErrs) {
  DisSendPolicy policy;
  const Eigen::Vector3d p0{6378137, 0, 0};
  EXPECT_EQ(policy.due(0, p0, Eigen::Matrix3d::Identity()), DisSendPolicy::Reason::first);
  DeadReckoningModel sent;
  sent.algorithm = DeadReckoning::fpw;
  sent.position_ecef_m = p0;
  sent.velocity_ecef_mps = {0, 100, 0};
  policy.sent(sent);
  const double a = 2.0, dt = 0.001;
  double tripped_s = -1;
  for (double t = dt; t < 3; t += dt) {
    const Eigen::Vector3d p = p0 + Eigen::Vector3d{0, 100 * t + 0.5 * a * t * t, 0};
    if (policy.due(t, p, Eigen::Matrix3d::Identity()) != DisSendPolicy::Reason::none) {
      EXPECT_EQ(policy.due(t, p, Eigen::Matrix3d::Identity()), DisSendPolicy::Reason::position);
      tripped_s = t;
      break;
    }
  }
  EXPECT_NEAR(tripped_s, std::sqrt(2.0 / a), 1.5 * dt);
}

TEST(DisSendPolicy, OrientationThresholdAndHeartbeat) {
  DisSendPolicy policy({1.0, 3 * kDeg, 5.0});
  DeadReckoningModel sent;
  sent.algorithm = DeadReckoning::rvw;
  policy.sent(sent);
  const Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // An unannounced yaw rate of 10 deg/s crosses 3 deg at 0.3 s.
  EXPECT_EQ(policy.due(0.29, p, body_from_frame({0, 0, 2.9 * kDeg})), DisSendPolicy::Reason::none);
  EXPECT_EQ(policy.due(0.31, p, body_from_frame({0, 0, 3.1 * kDeg})), DisSendPolicy::Reason::orientation);
  // Standing still: nothing until the heartbeat.
  EXPECT_EQ(policy.due(4.99, p, Eigen::Matrix3d::Identity()), DisSendPolicy::Reason::none);
  EXPECT_EQ(policy.due(5.0, p, Eigen::Matrix3d::Identity()), DisSendPolicy::Reason::heartbeat);
}

}  // namespace
}  // namespace pheagle::net
