// The channel math against hand-worked values: the thesis's smoothing as a
// cutoff, calibration and dead band, negation, reversed, square-root and
// clamped gauges.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "cab/channel_math.h"

namespace pheagle::cab {
namespace {

TEST(Smoothing, ThesisCutoffGivesPointFourAtTwentyFourHertz) {
  // tau = (1/24) / ln(1/0.6) = 0.081566 s; f_c = 1 / (2 pi tau).
  const double tau_s = (1.0 / 24.0) / std::log(1.0 / 0.6);
  EXPECT_NEAR(thesis_smoothing_cutoff_Hz(), 1.0 / (2.0 * std::numbers::pi * tau_s), 1e-12);
  EXPECT_NEAR(thesis_smoothing_cutoff_Hz(), 1.951, 5e-4);
  EXPECT_NEAR(smoothing_alpha(thesis_smoothing_cutoff_Hz(), 1.0 / 24.0), 0.4, 1e-12);
  EXPECT_NEAR(smoothing_alpha(thesis_smoothing_cutoff_Hz(), 0.01), 1.0 - std::exp(-0.01 / tau_s), 1e-12);
  EXPECT_DOUBLE_EQ(smoothing_alpha(0.0, 0.01), 1.0);
}

TEST(Smoothing, SameStepResponseAtOneHundredHertzAsTheThesisAtTwentyFour) {
  // A unit step: the thesis's 24 Hz recursion and the 100 Hz one both follow
  // 1 - exp(-t / tau) at their own sample times (the exact discretization).
  const double tau_s = (1.0 / 24.0) / std::log(1.0 / 0.6);
  double y24 = 0.0;
  for (int k = 1; k <= 12; ++k) {
    y24 = 0.4 * 1.0 + 0.6 * y24;
    EXPECT_NEAR(y24, 1.0 - std::exp(-k / 24.0 / tau_s), 1e-12);
  }
  const double a = smoothing_alpha(thesis_smoothing_cutoff_Hz(), 0.01);
  double y100 = 0.0;
  for (int k = 1; k <= 50; ++k) y100 = smooth(y100, 1.0, a);
  EXPECT_NEAR(y100, 1.0 - std::exp(-0.5 / tau_s), 1e-12);
  // At 0.5 s both agree to the step's value (12/24 s = 50/100 s).
  EXPECT_NEAR(y100, y24, 1e-12);
}

AdChannel stick(bool negate = false) {
  AdChannel ch;
  ch.min = -1.0;
  ch.max = 1.0;
  ch.negate = negate;
  return ch;
}

TEST(AdValue, LinearMapOfTheVoltsRangeAndNegation) {
  AdChannel throttle;
  throttle.min = 0.0;
  throttle.max = 1.0;
  EXPECT_DOUBLE_EQ(ad_value(-5.0, throttle), 0.0);
  EXPECT_DOUBLE_EQ(ad_value(5.0, throttle), 1.0);
  EXPECT_DOUBLE_EQ(ad_value(2.5, throttle), 0.75);
  EXPECT_DOUBLE_EQ(ad_value(2.5, stick()), 0.5);
  EXPECT_DOUBLE_EQ(ad_value(2.5, stick(true)), -0.5);
  EXPECT_DOUBLE_EQ(ad_value(5.0, stick(true)), -1.0);
  EXPECT_DOUBLE_EQ(ad_value(7.0, stick()), 1.0);  // beyond the end clamps
}

TEST(AdValue, AsymmetricCalibrationAndDeadBand) {
  AdChannel ch = stick();
  ch.calibration = {0.2, -4.8, 4.6, 0.1};  // centre 0.2 V, ends -4.8 / 4.6 V
  EXPECT_DOUBLE_EQ(ad_value(0.2, ch), 0.0);
  EXPECT_DOUBLE_EQ(ad_value(4.6, ch), 1.0);
  EXPECT_DOUBLE_EQ(ad_value(-4.8, ch), -1.0);
  // Within the dead band (|n| <= 0.1): zero. n = 0.05 at 0.2 + 0.05 * 4.4 V.
  EXPECT_DOUBLE_EQ(ad_value(0.2 + 0.05 * 4.4, ch), 0.0);
  // n = 0.55 -> (0.55 - 0.1) / 0.9 = 0.5; n = -0.55 on the low side.
  EXPECT_NEAR(ad_value(0.2 + 0.55 * 4.4, ch), 0.5, 1e-12);
  EXPECT_NEAR(ad_value(0.2 - 0.55 * 5.0, ch), -0.5, 1e-12);
  // Continuous at the dead band's edge.
  EXPECT_NEAR(ad_value(0.2 + 0.1000001 * 4.4, ch), 0.0, 1e-6);
}

DaChannel gauge(double min, double max, GaugeScale scale = GaugeScale::linear) {
  DaChannel ch;
  ch.min = min;
  ch.max = max;
  ch.scale = scale;
  return ch;
}

TEST(GaugeVolts, LinearReversedAndClamped) {
  const DaChannel airspeed = gauge(0.0, 700.0);
  EXPECT_DOUBLE_EQ(gauge_volts(0.0, airspeed), -5.0);
  EXPECT_DOUBLE_EQ(gauge_volts(350.0, airspeed), 0.0);
  EXPECT_DOUBLE_EQ(gauge_volts(700.0, airspeed), 5.0);
  EXPECT_DOUBLE_EQ(gauge_volts(900.0, airspeed), 5.0);
  EXPECT_DOUBLE_EQ(gauge_volts(-50.0, airspeed), -5.0);
  const DaChannel sideslip = gauge(15.0, -15.0);  // reversed
  EXPECT_DOUBLE_EQ(gauge_volts(15.0, sideslip), -5.0);
  EXPECT_DOUBLE_EQ(gauge_volts(-15.0, sideslip), 5.0);
  EXPECT_DOUBLE_EQ(gauge_volts(7.5, sideslip), -2.5);
  EXPECT_DOUBLE_EQ(gauge_volts(-40.0, sideslip), 5.0);
  DaChannel unclamped = gauge(0.0, 100.0);
  unclamped.clamp = false;
  unclamped.volts_min_V = -4.0;
  unclamped.volts_max_V = 4.0;
  EXPECT_DOUBLE_EQ(gauge_volts(110.0, unclamped), 4.8);
}

TEST(GaugeVolts, SquareRootScaleOfTheVerticalSpeedIndicator) {
  const DaChannel vsi = gauge(-6000.0, 6000.0, GaugeScale::square_root);
  // 1500 ft/min: sqrt(1500) / sqrt(6000) = 0.5 of the half scale -> 2.5 V.
  EXPECT_NEAR(gauge_volts(1500.0, vsi), 2.5, 1e-12);
  EXPECT_NEAR(gauge_volts(-1500.0, vsi), -2.5, 1e-12);
  EXPECT_NEAR(gauge_volts(6000.0 / 16.0, vsi), 1.25, 1e-12);
  EXPECT_DOUBLE_EQ(gauge_volts(0.0, vsi), 0.0);
  EXPECT_DOUBLE_EQ(gauge_volts(9000.0, vsi), 5.0);
}

TEST(GaugeVolts, NegatedInputOfTheSlipBall) {
  DaChannel ball = gauge(-1.0, 1.0);
  ball.negate = true;
  EXPECT_DOUBLE_EQ(gauge_volts(0.5, ball), -2.5);
}

}  // namespace
}  // namespace pheagle::cab
