// The simulated stick under its feel: a canned pilot force against the
// 2nd-order analytic solution and the steady deflection the gradient
// predicts, the breakout, the travel stops.
#include <gtest/gtest.h>

#include <cmath>

#include "control/control_test_util.h"

namespace pheagle::test {
namespace {

// stick_model (m) + feel_axis (K, C): m x'' + C x' + K x = F_pilot.
struct StickRig {
  StickRig(const std::string& feel, double pilot_lbf, double dt = 0.001) : rig(dt) {
    rig.source("pilot", [pilot_lbf](double) { return pilot_lbf; });
    rig.add("stick_model", "stick", "mass_lbf_s2_per_travel = 0.02\n");
    rig.add("feel_axis", "feel", feel);
    rig.connect("stick", "motor_force_lbf", "feel.force_lbf");
    rig.connect("stick", "pilot_force_lbf", "pilot.y");
    rig.connect("feel", "position", "stick.position");
    rig.connect("feel", "rate_1ps", "stick.rate_1ps");
    rig.build();
  }
  Rig rig;
};

TEST(StickModel, StepOfPilotForceIsTheUnderdampedSecondOrderResponse) {
  const double m = 0.02, k = 20.0, c = 0.3, f = 5.0;
  const double wn = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(m * k));
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  ASSERT_LT(zeta, 1.0);
  StickRig s("spring_lbf_per_travel = 20.0\ndamping_lbf_s_per_travel = 0.3\n", f);
  Simulation& sim = *s.rig.sim;
  for (int i = 0; i <= 1000; ++i) {
    const double t = sim.time_s();
    const double x = f / k *
                     (1.0 - std::exp(-zeta * wn * t) *
                                (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
    // RK4 at wn dt = 0.032: global error ~ (wn dt)^4 / 120 of the amplitude.
    ASSERT_NEAR(s.rig.y("stick.position"), x, 1e-7) << t;
    sim.step();
  }
}

TEST(StickModel, SteadyDeflectionIsPilotForceOverTheGradientPastTheBreakout) {
  // 8 lbf against a 2 lbf breakout and 24 lbf per travel: (8 - 2) / 24.
  StickRig s("breakout_lbf = 2.0\nspring_lbf_per_travel = 24.0\ndamping_lbf_s_per_travel = 0.6\n", 8.0);
  s.rig.sim->run_until(3.0);
  EXPECT_NEAR(s.rig.y("stick.position"), 0.25, 1e-9);
  EXPECT_NEAR(s.rig.y("feel.force_lbf"), -8.0, 1e-8);
}

TEST(StickModel, PilotForceBelowTheBreakoutBarelyMovesTheStick) {
  // 1.5 lbf against 2 lbf of breakout over 0.02 of travel: 0.015 of travel.
  StickRig s("breakout_lbf = 2.0\nbreakout_width = 0.02\ndamping_lbf_s_per_travel = 0.6\n", 1.5);
  s.rig.sim->run_until(3.0);
  EXPECT_NEAR(s.rig.y("stick.position"), 0.015, 1e-9);
}

TEST(StickModel, TravelStopsHoldTheStick) {
  StickRig s("spring_lbf_per_travel = 10.0\ndamping_lbf_s_per_travel = 0.6\n", 40.0);
  Simulation& sim = *s.rig.sim;
  for (int i = 0; i < 2000; ++i) {
    sim.step();
    ASSERT_LE(s.rig.y("stick.position"), 1.0);
  }
  EXPECT_EQ(s.rig.y("stick.position"), 1.0);
  EXPECT_EQ(s.rig.y("stick.rate_1ps"), 0.0);
}

TEST(StickModel, BadInput) {
  EXPECT_LOAD_ERROR("stick_model", "mass_lbf_s2_per_travel = 0.0\n", 1, "mass_lbf_s2_per_travel",
                    "a positive grip mass", "0");
  EXPECT_LOAD_ERROR("stick_model", "initial_position = 1.5\n", 1, "initial_position", "-1..1", "1.5");
}

}  // namespace
}  // namespace pheagle::test
