// feel_axis, each term against its equation (the block's help), with the
// inputs set by hand so every expected force is computed here, not by the block.
#include <gtest/gtest.h>

#include <cmath>

#include "control/control_test_util.h"
#include "sim/units.h"

namespace pheagle::test {
namespace {

// A rig with one feel_axis whose inputs are plain variables.
struct FeelRig {
  explicit FeelRig(const std::string& toml, bool feedback = false, double dt = 0.01) : rig(dt) {
    rig.source("x", [this](double) { return x; });
    rig.source("rate", [this](double t) { return rate(t); });
    rig.source("qbar", [this](double) { return qbar; });
    rig.source("trim", [this](double) { return trim; });
    rig.source("beep", [this](double) { return beep; });
    rig.source("cue", [this](double) { return cue; });
    rig.add("feel_axis", "feel", toml);
    rig.connect("feel", "position", "x.y");
    rig.connect("feel", "rate_1ps", "rate.y");
    rig.connect("feel", "qbar_psf", "qbar.y");
    rig.connect("feel", "trim_position", "trim.y");
    rig.connect("feel", "trim_beep", "beep.y");
    rig.connect("feel", "cue_lbf", "cue.y");
    if (feedback) {
      rig.source("fb", [this](double) { return fb; });
      rig.connect("feel", "feedback", "fb.y");
    }
    rig.build();
  }
  double force() {
    rig.sim->reevaluate();
    return rig.y("feel.force_lbf");
  }
  double x = 0, qbar = 0, trim = 0, beep = 0, cue = 0, fb = 0;
  std::function<double(double)> rate = [](double) { return 0.0; };
  Rig rig;
};

TEST(FeelAxis, SpringIsTheGradientTimesTheDeflection) {
  FeelRig f("spring_lbf_per_travel = 24.0\n");
  for (double x : {-0.8, -0.25, 0.0, 0.1, 0.5}) {
    f.x = x;
    EXPECT_NEAR(f.force(), -24.0 * x, 1e-12) << x;
  }
}

TEST(FeelAxis, SpringPerInchIsPerTravelTimesTheTravel) {
  FeelRig f("axis = \"roll\"\nspring_lbf_per_in = 2.0\n");  // roll travel 3 in
  f.x = 0.5;
  EXPECT_NEAR(f.force(), -2.0 * 3.0 * 0.5, 1e-12);
}

TEST(FeelAxis, BreakoutRampsToItsForceOverItsWidthThenStays) {
  FeelRig f("breakout_lbf = 3.0\nbreakout_width = 0.02\n");
  f.x = 0.01;  // half the width: half the breakout
  EXPECT_NEAR(f.force(), -1.5, 1e-12);
  f.x = -0.5;
  EXPECT_NEAR(f.force(), 3.0, 1e-12);
  f.x = 0.9;
  EXPECT_NEAR(f.force(), -3.0, 1e-12);
}

TEST(FeelAxis, DampingOpposesTheRate) {
  FeelRig f("damping_lbf_s_per_travel = 0.8\n");
  f.rate = [](double) { return 2.5; };
  EXPECT_NEAR(f.force(), -2.0, 1e-12);
}

// A rate ramp of constant acceleration a: the estimate (rate - r_f)/tau,
// r_f' = (rate - r_f)/tau, is a (1 - e^{-t/tau}) (first-order lag of a ramp).
TEST(FeelAxis, InertiaOpposesTheEstimatedAcceleration) {
  const double a = 3.0, tau = 0.05, m = 0.4;
  FeelRig f("inertia_lbf_s2_per_travel = 0.4\naccel_filter_s = 0.05\n", false, 0.001);
  f.rate = [a](double t) { return a * t; };
  Simulation& sim = *f.rig.sim;
  for (int k = 0; k <= 300; ++k) {
    const double t = sim.time_s();
    ASSERT_NEAR(f.rig.y("feel.force_lbf"), -m * a * (1.0 - std::exp(-t / tau)), 1e-9) << t;
    sim.step();
  }
}

TEST(FeelAxis, ThesisFeedbackPitchIs8LbfPerGAboutOneG) {
  FeelRig f("axis = \"pitch\"\nthesis_feedback = true\n", true);
  f.fb = 2.5;  // a 2.5 g pull-up: 1.5 g above level flight
  EXPECT_NEAR(f.force(), -8.0 * 1.5, 1e-12);
  f.fb = 1.0;
  EXPECT_NEAR(f.force(), 0.0, 1e-12);
}

TEST(FeelAxis, ThesisFeedbackRollIs1LbfPerDegPerSecond) {
  FeelRig f("axis = \"roll\"\nthesis_feedback = true\n", true);
  f.fb = 10.0 * kRadPerDeg;  // p = 10 deg/s, wired in rad/s
  EXPECT_NEAR(f.force(), -10.0, 1e-12);
}

// Right pedal (+) yaws the nose right: beta -4 deg. The pedal is pushed
// back (-) with 1 lbf per deg.
TEST(FeelAxis, ThesisFeedbackYawIs1LbfPerDegOfSideslip) {
  FeelRig f("axis = \"yaw\"\nthesis_feedback = true\n", true);
  f.fb = -4.0 * kRadPerDeg;
  EXPECT_NEAR(f.force(), -4.0, 1e-12);
}

TEST(FeelAxis, FeedbackOfAnySignalWithItsGradientInUnits) {
  // 0.5 lbf per 1 deg of pitch attitude, wired in rad, about 2 deg.
  FeelRig f("feedback_unit = \"rad\"\nfeedback_lbf = 0.5\nfeedback_per = \"1 deg\"\n"
            "feedback_reference = \"2 deg\"\n",
            true);
  f.fb = 6.0 * kRadPerDeg;
  EXPECT_NEAR(f.force(), -0.5 * 4.0, 1e-12);
}

TEST(FeelAxis, DynamicPressureScalesTheSpringOnly) {
  FeelRig f("spring_lbf_per_travel = 10.0\nqbar_ref_psf = 50.0\nfeedback_unit = \"g\"\n"
            "feedback_lbf = 8.0\nfeedback_reference = 1.0\n",
            true);
  f.x = 0.5;
  f.fb = 2.0;
  f.qbar = 100.0;  // twice the reference: twice the spring force
  EXPECT_NEAR(f.force(), -2.0 * 10.0 * 0.5 - 8.0, 1e-12);
  f.qbar = 25.0;
  EXPECT_NEAR(f.force(), -0.5 * 10.0 * 0.5 - 8.0, 1e-12);
}

TEST(FeelAxis, ForceIsLimitedAndTheCommandIsNormalizedByTheLimit) {
  FeelRig f("axis = \"roll\"\nspring_lbf_per_travel = 40.0\n");  // roll: 25 lbf
  f.x = 0.25;
  EXPECT_NEAR(f.force(), -10.0, 1e-12);
  EXPECT_NEAR(f.rig.y("feel.force_cmd"), -10.0 / 25.0, 1e-12);
  f.x = -0.9;
  EXPECT_NEAR(f.force(), 25.0, 1e-12);
  EXPECT_NEAR(f.rig.y("feel.force_cmd"), 1.0, 1e-12);
  f.x = 0.0;
  f.cue = -400.0;
  EXPECT_NEAR(f.force(), -25.0, 1e-12);
  EXPECT_NEAR(f.rig.y("feel.force_cmd"), -1.0, 1e-12);
}

TEST(FeelAxis, TrimOffsetAndTrimChannelMoveTheZeroForcePoint) {
  FeelRig f("spring_lbf_per_travel = 20.0\nbreakout_lbf = 2.0\ntrim_offset = 0.1\n");
  f.trim = 0.2;
  f.x = 0.3;
  EXPECT_NEAR(f.force(), 0.0, 1e-12);
  EXPECT_NEAR(f.rig.y("feel.zero_force_position"), 0.3, 1e-12);
  f.x = 0.5;  // 0.2 past the trim: breakout plus spring
  EXPECT_NEAR(f.force(), -2.0 - 20.0 * 0.2, 1e-12);
}

TEST(FeelAxis, BeepTrimMovesTheZeroForcePointAtItsRate) {
  FeelRig f("spring_lbf_per_travel = 20.0\ntrim_rate_1ps = 0.25\n");
  Simulation& sim = *f.rig.sim;
  f.beep = 1.0;
  for (int k = 0; k < 100; ++k) sim.step();  // 1 s of nose-up beep
  f.beep = 0.0;
  for (int k = 0; k < 50; ++k) sim.step();  // released: the trim holds
  EXPECT_NEAR(f.rig.y("feel.zero_force_position"), 0.25, 1e-12);
  f.x = 0.25;
  EXPECT_NEAR(f.force(), 0.0, 1e-12);
  f.beep = -1.0;
  for (int k = 0; k < 1000; ++k) sim.step();  // 10 s nose down: stops at -1
  EXPECT_NEAR(f.rig.y("feel.zero_force_position"), -1.0, 1e-12);
}

TEST(FeelAxis, GradientsAreLiveTunable) {
  FeelRig f("spring_lbf_per_travel = 20.0\n");
  f.x = 0.5;
  EXPECT_NEAR(f.force(), -10.0, 1e-12);
  f.rig.set("feel", "spring_lbf_per_travel", {30.0});
  EXPECT_NEAR(f.force(), -15.0, 1e-12);
  f.rig.set("feel", "max_force_lbf", {-5.0});  // a live limit is taken by magnitude
  EXPECT_NEAR(f.force(), -5.0, 1e-12);
}

TEST(FeelAxis, AFeedbackThatIsSetMustBeWired) {
  Rig rig;
  rig.source("x", [](double) { return 0.0; });
  rig.add("feel_axis", "feel", "axis = \"pitch\"\nthesis_feedback = true\n");
  rig.connect("feel", "position", "x.y");
  try {
    rig.build();
    FAIL() << "built without its feedback";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("feedback"), std::string::npos) << e.what();
  }
}

TEST(FeelAxis, BadInput) {
  EXPECT_LOAD_ERROR("feel_axis", "axis = \"elevator\"\n", 1, "axis", "\"pitch\", \"roll\" or \"yaw\"",
                    "elevator");
  EXPECT_LOAD_ERROR("feel_axis", "max_force_lbf = 0.0\n", 1, "max_force_lbf", "a positive force limit",
                    "0");
  EXPECT_LOAD_ERROR("feel_axis", "breakout_lbf = -1.0\n", 1, "breakout_lbf", "zero or more", "-1");
  EXPECT_LOAD_ERROR("feel_axis", "feedback_lbf = 8.0\n", 1, "feedback_lbf", "the unit of the signal",
                    "no feedback_unit");
  EXPECT_LOAD_ERROR("feel_axis", "thesis_feedback = true\n", 1, "thesis_feedback", "an axis",
                    "no axis");
  EXPECT_LOAD_ERROR("feel_axis", "spring_lbf_per_travel = 1.0\nspring_lbf_per_in = 2.0\n", 2,
                    "spring_lbf_per_in", "not both", "2");
}

}  // namespace
}  // namespace pheagle::test
