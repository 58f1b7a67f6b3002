// A view's state at its display time, against closed forms of motions the
// interpolation must reproduce exactly.
#include "net/view_interpolation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pheagle::net {
namespace {

// A steady roll at p about body x, flying north at 200 ft/s at 1000 ft.
VehicleSnapshot rolling(double t) {
  VehicleSnapshot s;
  s.time_s = t;
  s.north_ft = 200 * t;
  s.alt_ft = 1000 + 10 * t;
  s.phi_rad = std::remainder(1.0 * t, 2 * M_PI);  // p = 1 rad/s
  s.psi_rad = std::remainder(3.0 + 0.5 * t, 2 * M_PI);  // passes +-pi
  s.q0 = std::cos(0.5 * t);
  s.q1 = std::sin(0.5 * t);
  s.q2 = s.q3 = 0;
  s.vt_fps = 200;
  return s;
}

TEST(ViewInterpolation, BetweenTheTwoIsTheLine) {
  const ViewState v = state_at_display_time(rolling(1.0), rolling(1.1), 1.025);
  EXPECT_EQ(v.mode, ViewMode::interpolated);
  EXPECT_NEAR(v.state.time_s, 1.025, 1e-12);
  EXPECT_NEAR(v.state.north_ft, 205, 1e-9);
  EXPECT_NEAR(v.state.alt_ft, 1010.25, 1e-9);
  EXPECT_NEAR(v.state.phi_rad, 1.025, 1e-12);
  EXPECT_NEAR(v.state.q0, std::cos(0.5125), 1e-12);
  EXPECT_NEAR(v.state.q1, std::sin(0.5125), 1e-12);
}

TEST(ViewInterpolation, HeadingTakesTheShortWayAcrossPlusMinusPi) {
  // psi goes 3.55 -> 3.60 rad, i.e. -2.733 -> -2.683 after wrapping past pi.
  const ViewState v = state_at_display_time(rolling(1.1), rolling(1.2), 1.15);
  EXPECT_NEAR(std::remainder(v.state.psi_rad - (3.0 + 0.575), 2 * M_PI), 0, 1e-12);
  const ViewState w = state_at_display_time(rolling(0.2), rolling(0.4), 0.3);  // 3.1 -> 3.2 rad
  EXPECT_NEAR(std::remainder(w.state.psi_rad - 3.15, 2 * M_PI), 0, 1e-12);
}

TEST(ViewInterpolation, ExtrapolatesAtMostOneStepThenHolds) {
  const ViewState e = state_at_display_time(rolling(2.0), rolling(2.1), 2.17);
  EXPECT_EQ(e.mode, ViewMode::extrapolated);
  EXPECT_NEAR(e.state.north_ft, 434, 1e-9);
  EXPECT_NEAR(e.state.phi_rad, 2.17, 1e-12);
  EXPECT_NEAR(e.state.q1, std::sin(1.085), 1e-12);
  const ViewState h = state_at_display_time(rolling(2.0), rolling(2.1), 9.0);
  EXPECT_EQ(h.mode, ViewMode::held);
  EXPECT_NEAR(h.state.time_s, 2.2, 1e-12);
  EXPECT_NEAR(h.state.north_ft, 440, 1e-9);
  const ViewState before = state_at_display_time(rolling(2.0), rolling(2.1), 1.0);
  EXPECT_EQ(before.mode, ViewMode::held);
  EXPECT_EQ(before.state.north_ft, 400);
}

TEST(ViewInterpolation, QuaternionSignFlipIsTheSameAttitude) {
  VehicleSnapshot a = rolling(1.0), b = rolling(1.1);
  b.q0 = -b.q0;
  b.q1 = -b.q1;
  const ViewState v = state_at_display_time(a, b, 1.05);
  EXPECT_NEAR(std::abs(v.state.q0), std::cos(0.525), 1e-12);
  EXPECT_NEAR(std::abs(v.state.q1), std::sin(0.525), 1e-12);
}

TEST(ViewInterpolation, NoTimeBetweenTheTwoHoldsTheNewest) {
  const ViewState v = state_at_display_time(rolling(1.0), rolling(1.0), 1.5);
  EXPECT_EQ(v.mode, ViewMode::held);
  EXPECT_EQ(v.state.north_ft, 200);
}

}  // namespace
}  // namespace pheagle::net
