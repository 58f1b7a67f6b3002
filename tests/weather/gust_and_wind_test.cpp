// The discrete 1-cosine gust's shape (MIL-F-8785C 3.7.4) and the steady
// wind with its logarithmic shear (MIL-F-8785C 3.7.3.3).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fdm/weather/discrete_gust.h"
#include "fdm/weather/steady_wind.h"

namespace pheagle::weather {
namespace {

TEST(DiscreteGustShape, RampsSmoothlyFromCalmToTheAmplitudeOverTheGustLength) {
  const DiscreteGustAxis a{12.0, 120.0};
  EXPECT_EQ(one_minus_cosine_fps(a, -5.0), 0.0);
  EXPECT_EQ(one_minus_cosine_fps(a, 0.0), 0.0);
  EXPECT_NEAR(one_minus_cosine_fps(a, 60.0), 6.0, 1e-12);        // half way: half
  EXPECT_NEAR(one_minus_cosine_fps(a, 30.0), 6.0 * (1 - std::sqrt(0.5)), 1e-12);
  EXPECT_EQ(one_minus_cosine_fps(a, 120.0), 12.0);
  EXPECT_EQ(one_minus_cosine_fps(a, 500.0), 12.0);               // holds
  // Smooth at both ends (zero slope), steepest at the middle, v_m pi / (2 d_m).
  const double h = 1e-4;
  const auto slope = [&](double x) {
    return (one_minus_cosine_fps(a, x + h) - one_minus_cosine_fps(a, x - h)) / (2 * h);
  };
  EXPECT_NEAR(slope(h), 0.0, 1e-4);
  EXPECT_NEAR(slope(120.0 - h), 0.0, 1e-4);
  EXPECT_NEAR(slope(60.0), 12.0 * std::numbers::pi / 240.0, 1e-8);
  // The area under the ramp is v_m d_m / 2 (Simpson, 200 intervals).
  double area = 0;
  for (int i = 0; i <= 200; ++i) {
    const double w = (i == 0 || i == 200) ? 1 : (i % 2 ? 4 : 2);
    area += w * one_minus_cosine_fps(a, 120.0 * i / 200.0);
  }
  area *= 120.0 / 200.0 / 3.0;
  EXPECT_NEAR(area, 12.0 * 120.0 / 2.0, 1e-6);
}

TEST(DiscreteGustShape, AxesAreIndependentAndStartWhereTold) {
  DiscreteGust g;
  g.w = {-20.0, 200.0};
  g.v = {5.0, 50.0};
  g.start_ft = 1000.0;
  EXPECT_EQ(discrete_gust_body_fps(g, 999.0), Eigen::Vector3d::Zero());
  const Eigen::Vector3d mid = discrete_gust_body_fps(g, 1050.0);
  EXPECT_EQ(mid[0], 0.0);
  EXPECT_NEAR(mid[1], 5.0, 1e-12);    // v's ramp is over
  EXPECT_NEAR(mid[2], -10.0 * (1 - std::cos(std::numbers::pi / 4)), 1e-12);
}

TEST(SteadyWindShear, LogarithmicProfileThroughTheTwentyFootWind) {
  EXPECT_DOUBLE_EQ(shear_factor(ShearTerrain::kTerminalPhase, 20.0), 1.0);
  EXPECT_DOUBLE_EQ(shear_factor(ShearTerrain::kOtherPhases, 20.0), 1.0);
  // By hand: ln(1000/0.15)/ln(20/0.15) = 8.8049/4.8929 = 1.7995;
  //          ln(5/0.15)/ln(20/0.15) = 3.5066/4.8929 = 0.7167.
  EXPECT_NEAR(shear_factor(ShearTerrain::kTerminalPhase, 1000.0), 1.7995, 1e-4);
  EXPECT_NEAR(shear_factor(ShearTerrain::kTerminalPhase, 5.0), 0.7167, 1e-4);
  // Rougher terrain, stronger shear: ln(5/2)/ln(10) = 0.3979.
  EXPECT_NEAR(shear_factor(ShearTerrain::kOtherPhases, 5.0), 0.3979, 1e-4);
  // The standard's range is 3 .. 1000 ft: held outside it.
  EXPECT_EQ(shear_factor(ShearTerrain::kTerminalPhase, 0.5), shear_factor(ShearTerrain::kTerminalPhase, 3.0));
  EXPECT_EQ(shear_factor(ShearTerrain::kTerminalPhase, 5000.0),
            shear_factor(ShearTerrain::kTerminalPhase, 1000.0));
}

TEST(SteadyWindShear, DirectionIsWhereTheWindBlowsFrom) {
  SteadyWind w;
  w.speed_fps = 20.0;
  w.shear = false;
  w.from_rad = 270.0 * std::numbers::pi / 180.0;  // from the west
  const Eigen::Vector3d west = steady_wind_ned_fps(w, 500.0);
  EXPECT_NEAR(west[0], 0.0, 1e-12);
  EXPECT_NEAR(west[1], 20.0, 1e-12);  // moves east
  EXPECT_EQ(west[2], 0.0);
  w.from_rad = 0.0;  // a north wind blows south
  EXPECT_NEAR(steady_wind_ned_fps(w, 500.0)[0], -20.0, 1e-12);
  w.shear = true;  // at 20 ft the speed is the 20-ft wind, at 5 ft 72% of it
  EXPECT_NEAR(steady_wind_ned_fps(w, 20.0).norm(), 20.0, 1e-12);
  EXPECT_NEAR(steady_wind_ned_fps(w, 5.0).norm(), 20.0 * 0.7167, 1e-3);
}

}  // namespace
}  // namespace pheagle::weather
