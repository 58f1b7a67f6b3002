// When a vehicle's PDUs go out: once at the start, then only when others'
// dead reckoning would be wrong, at the heartbeat, or at a configured rate.
#include "net/dis_publisher.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace pheagle::net {
namespace {

constexpr double kDeg = M_PI / 180.0;
const FlatEarthOrigin kOrigin{35.0 * kDeg, -120.6 * kDeg, 60.0, 0.0};

// Straight and level north at 200 ft/s; after t_turn_s a 10 deg/s turn.
VehicleSnapshot flight(double t, double t_turn_s = 1e9) {
  VehicleSnapshot s;
  s.time_s = t;
  s.alt_ft = 2000;
  s.north_ft = 200 * t;
  s.vnorth_fps = 200;
  s.u_fps = 200;
  if (t > t_turn_s) s.psi_rad = 10 * kDeg * (t - t_turn_s);  // unannounced: r stays 0 in the PDU
  return s;
}

int pdus_over(DisPublisher& pub, double seconds, double t_turn_s = 1e9) {
  std::array<std::byte, kEntityStatePduBytes> buf{};
  int n = 0;
  for (int i = 0; i <= static_cast<int>(seconds * 100); ++i) {
    const double t = 0.01 * i;
    if (pub.step(flight(t, t_turn_s), t, t, buf) != 0) ++n;
  }
  return n;
}

TEST(DisPublisher, StraightFlightSendsOnlyTheFirstPduAndHeartbeats) {
  DisIdentity id;
  id.dr_algorithm = DeadReckoning::fpw;
  DisPublisher pub(kOrigin, id);
  // 12 s: the first PDU, then heartbeats at 5 and 10 s. FPW extrapolates a
  // straight ECEF line; the sim's curvilinear path leaves it by d^2/2R, 0.4 m
  // after 1.2 km, inside the 1 m threshold within the 5 s heartbeat.
  EXPECT_EQ(pdus_over(pub, 12.0), 3);
  EXPECT_EQ(pub.last_reason(), DisSendPolicy::Reason::none);
}

TEST(DisPublisher, AnUnannouncedTurnTripsTheOrientationThreshold) {
  DisIdentity id;
  id.dr_algorithm = DeadReckoning::rvw;
  DisPublisher pub(kOrigin, id);
  std::array<std::byte, kEntityStatePduBytes> buf{};
  ASSERT_NE(pub.step(flight(0), 0, 0, buf), 0u);
  double first_resend_s = -1;
  for (int i = 1; i <= 200 && first_resend_s < 0; ++i) {
    const double t = 0.01 * i;
    if (pub.step(flight(t, 1.0), t, t, buf) != 0) first_resend_s = t;
  }
  // 3 deg at 10 deg/s after the turn starts at 1 s: 1.3 s (+ one step).
  EXPECT_NEAR(first_resend_s, 1.31, 0.011);
  EXPECT_EQ(pub.last_reason(), DisSendPolicy::Reason::orientation);
}

TEST(DisPublisher, AFixedRateIsAFloor) {
  DisIdentity id;
  DisPublisher pub(kOrigin, id, {}, 5.0);
  EXPECT_EQ(pdus_over(pub, 2.0), 11);  // t = 0, 0.2, ..., 2.0
}

}  // namespace
}  // namespace pheagle::net
