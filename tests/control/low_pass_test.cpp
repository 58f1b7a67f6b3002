#include <gtest/gtest.h>

#include <cmath>

#include "control_test_util.h"

namespace pheagle::test {
namespace {

TEST(LowPass, FirstOrderStepIsOneMinusExp) {
  Rig rig;  // dt 0.01, RK4
  rig.add("constant", "step", "value = 1.0\n");
  rig.add("low_pass", "lp", "tau_s = 0.5\nk = 3.0\n");
  rig.connect("lp", "u", "step.y");
  Simulation& sim = rig.build();
  EXPECT_FALSE(sim.diagram().find_block("lp")->inputs()[0].feedthrough);
  for (int k = 0; k <= 300; ++k) {
    const double t = sim.time_s();
    // RK4's global error on the mode 3 e^{-t/tau}: at most 3 z^4 / (120 e),
    // z = dt/tau = 0.02, i.e. 1.5e-9; 1e-8 leaves room for rounding.
    ASSERT_NEAR(rig.y("lp.y"), 3.0 * (1.0 - std::exp(-t / 0.5)), 1e-8) << "t = " << t;
    sim.step();
  }
}

// A sine of period 1 s (100 samples a period) through tau = 0.5 s: after the
// transient (10 tau), project the output on sin and cos over whole periods
// (exact orthogonality of sampled harmonics) to get gain and phase.
TEST(LowPass, FrequencyResponseMatchesTheTransferFunction) {
  const double w = 2.0 * M_PI, tau = 0.5;
  Rig rig;
  rig.source("sine", [w](double t) { return std::sin(w * t); });
  rig.add("low_pass", "lp", "tau_s = 0.5\n");
  rig.connect("lp", "u", "sine.y");
  Simulation& sim = rig.build();
  sim.run_until(10.0);  // 20 tau: the transient is e^-20 (2e-9) of its start
  double a = 0, b = 0;
  const int n = 300;  // three periods
  for (int k = 0; k < n; ++k) {
    const double t = sim.time_s();
    a += rig.y("lp.y") * std::sin(w * t);
    b += rig.y("lp.y") * std::cos(w * t);
    sim.step();
  }
  a *= 2.0 / n;
  b *= 2.0 / n;
  const double gain = std::hypot(a, b), phase = std::atan2(b, a);
  EXPECT_NEAR(gain, 1.0 / std::sqrt(1.0 + w * w * tau * tau), 1e-6);
  EXPECT_NEAR(phase, -std::atan(w * tau), 1e-6);
}

TEST(LowPass, SecondOrderStepMatchesTheUnderdampedSolution) {
  const double wn = 4.0, zeta = 0.3, wd = wn * std::sqrt(1 - zeta * zeta);
  Rig rig(0.005);
  rig.add("constant", "step", "value = 1.0\n");
  rig.add("low_pass", "lp", "wn_radps = 4.0\nzeta = 0.3\n");
  rig.connect("lp", "u", "step.y");
  Simulation& sim = rig.build();
  for (int k = 0; k <= 1000; ++k) {
    const double t = sim.time_s();
    const double y = 1.0 - std::exp(-zeta * wn * t) *
                               (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    ASSERT_NEAR(rig.y("lp.y"), y, 1e-8) << "t = " << t;
    sim.step();
  }
}

TEST(LowPass, TimeConstantIsTunable) {
  Rig rig;
  rig.add("constant", "step", "value = 1.0\n");
  rig.add("low_pass", "lp", "tau_s = 10.0\ninitial = 0.0\n");
  rig.connect("lp", "u", "step.y");
  Simulation& sim = rig.build();
  rig.set("lp", "tau_s", {0.2});
  sim.run_until(1.0);
  EXPECT_NEAR(rig.y("lp.y"), 1.0 - std::exp(-5.0), 1e-8);
}

TEST(LowPass, BadInput) {
  EXPECT_LOAD_ERROR("low_pass", "tau_s = 0.0\n", 1, "tau_s", "a positive number", "0");
  EXPECT_LOAD_ERROR("low_pass", "k = 1.0\n", 1, "tau_s", "a number in s", "nothing");
  EXPECT_LOAD_ERROR("low_pass", "wn_radps = 2.0\nzeta = -0.1\n", 2, "zeta", "zero or more", "-0.1");
  EXPECT_LOAD_ERROR("low_pass", "wn_radps = 2.0\ntau_s = 1.0\n", 2, "tau_s", "not both", "1");
  EXPECT_LOAD_ERROR("low_pass", "tau_s = 1.0\nzeta = 0.5\n", 2, "zeta", "wn_radps", "0.5");
  EXPECT_LOAD_ERROR("low_pass", "wn_radps = 0.0\n", 1, "wn_radps", "a positive number", "0");
  // dt is 0.01 s in these checks: a 1 ms pole cannot be stepped.
  EXPECT_LOAD_ERROR("low_pass", "tau_s = \"1 ms\"\n", 1, "tau_s", "half the base step", "1 ms");
}

}  // namespace
}  // namespace pheagle::test

namespace pheagle::test {
namespace {

TEST(LowPass, LiveTimeConstantIsHeldAtHalfTheStep) {
  Rig rig;
  rig.add("constant", "step", "value = 1.0\n");
  rig.add("low_pass", "lp", "tau_s = 1.0\n");
  rig.connect("lp", "u", "step.y");
  Simulation& sim = rig.build();
  rig.set("lp", "tau_s", {1e-6});
  EXPECT_EQ(sim.param("lp", "tau_s")[0], 0.005);
  ASSERT_TRUE(sim.run_until(1.0));  // stable: does not freeze on a non-finite state
  EXPECT_NEAR(rig.y("lp.y"), 1.0, 1e-9);
}

}  // namespace
}  // namespace pheagle::test
