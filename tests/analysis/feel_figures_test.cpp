// The feel's handling-quality figures against hand computation: the SAD's
// steady pull-up, roll and sideslip balances solved here by substitution
// (not Cramer's rule, as the code does), the feel's gradients added by hand,
// the Table V band written out, and `pheagle feel` on a shipped scenario.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>

#include "analysis/feel_figures.h"
#include "support/run_pheagle.h"
#include "support/temp_dir.h"

namespace pheagle::analysis {
namespace {

// A round-number SAD: V = 200 ft/s, rho = 0.002, S = 200, c = 5, b = 30,
// W = 3000 -> qbar = 40 psf, CW = 0.375, k = g c / 2V^2 = 32.174 * 5 / 80000.
SadData round_sad() {
  SadData s;
  s.u1_fps = 200;
  s.density_slugft3 = 0.002;
  s.wing_area_ft2 = 200;
  s.chord_ft = 5;
  s.span_ft = 30;
  s.weight_lbf = 3000;
  s.cla_per_rad = 5.0;
  s.clde_per_rad = 0.4;
  s.clq_hat = 4.0;
  s.cma_per_rad = -1.0;
  s.cmde_per_rad = -1.5;
  s.cmq_hat = -12.0;
  s.clp_hat = -0.5;
  s.clda_per_rad = 0.15;
  s.cnbeta_per_rad = 0.08;
  s.cndr_per_rad = -0.06;
  return s;
}

TEST(FeelFigures, SadSensitivitiesMatchTheBalancesSolvedByHand) {
  const double g = 32.174, k = g * 5.0 / (2.0 * 200.0 * 200.0), cw = 3000.0 / (40.0 * 200.0);
  // Moment: -1 da - 1.5 de = 12 k  ->  da = -12 k - 1.5 de.
  // Lift:    5 da + 0.4 de = cw - 4 k  ->  5 (-12 k - 1.5 de) + 0.4 de = cw - 4 k
  //          -> de = -(cw - 4 k + 60 k) / 7.1
  const double de = -(cw + 56.0 * k) / 7.1;
  const ControlSensitivity c = control_sensitivity(round_sad(), g);
  EXPECT_NEAR(c.elevator_per_g_rad, de, 1e-12);
  EXPECT_NEAR(c.n_per_alpha_g_per_rad, 40.0 * 200.0 * 5.0 / 3000.0, 1e-12);
  EXPECT_NEAR(c.aileron_per_roll_rate_s, 0.5 * 30.0 / 400.0 / 0.15, 1e-12);  // 0.25 rad per rad/s
  EXPECT_NEAR(c.rudder_per_sideslip, 0.08 / 0.06, 1e-12);
}

TEST(FeelFigures, ForcePerGIsTheNzGradientPlusTheSpringOverTheGearing) {
  ControlSensitivity a;
  a.elevator_per_g_rad = -0.1;
  a.n_per_alpha_g_per_rad = 12.0;
  FeelAxisSetting s{"feel", "pitch", 1.0, 0.02, 8.0, 4.0, 8.0, 50.0, -0.4};
  const FeelFigures f = feel_figures(s, a, AircraftClass::I, 3.8);
  // 0.25 travel per g: 8 lbf/g + 8 lbf/travel x 0.25 = 10 lbf/g; Table V
  // Level 1: max = max(min(240/12, 28), 56/2.8) = 20, min = max(21/12, 3) = 3.
  const Limit* per_g = nullptr;
  for (const auto& l : f.figures)
    if (l.name == "stick force per g") per_g = &l;
  ASSERT_NE(per_g, nullptr);
  EXPECT_NEAR(f.travel_per_unit, 0.25, 1e-12);
  EXPECT_NEAR(per_g->value, 10.0, 1e-12);
  EXPECT_NEAR(per_g->max, 20.0, 1e-12);
  EXPECT_NEAR(per_g->min, 3.0, 1e-12);
  EXPECT_TRUE(per_g->within());
  EXPECT_FALSE(per_g->confirmed);
  double lo = 0, hi = 0;
  pitch_force_per_g_limits(4.0, 3.8, 1, lo, hi);  // a low n/alpha: 240/4 = 60 capped at 28
  EXPECT_NEAR(hi, 28.0, 1e-12);
  EXPECT_NEAR(lo, 21.0 / 4.0, 1e-12);
}

TEST(FeelFigures, FeelCurveIsBreakoutPlusSpringLimited) {
  FeelAxisSetting s{"feel", "roll", 2.0, 0.1, 30.0, 3.0, 0.0, 25.0, 0.2};
  const FeelCurve c = feel_curve(s, 5);  // dx = -1, -0.5, 0, 0.5, 1
  ASSERT_EQ(c.force_lbf.size(), 5u);
  EXPECT_NEAR(c.deflection_in[3], 1.5, 1e-12);
  EXPECT_NEAR(c.force_lbf[2], 0.0, 1e-12);
  EXPECT_NEAR(c.force_lbf[3], 2.0 + 15.0, 1e-12);
  EXPECT_NEAR(c.force_lbf[4], 25.0, 1e-12);  // 32 lbf limited to 25
  EXPECT_NEAR(c.force_lbf[0], -25.0, 1e-12);
}

// The command on the shipped Navion feel: the pitch figure by hand from the
// scenario's numbers (8 lbf/g + 2 lbf/in x 4 in x elevator-per-g / -0.35) and
// the printed elevator per g; the plot written.
TEST(FeelCommand, ReportsTheScenarioFiguresAndWritesTheFeelCurves) {
  const auto dir = pheagle::testing::empty_temp_dir("feel_command");
  const auto r = pheagle::testing::run_pheagle("feel " + pheagle::testing::shipped_scenario("navion_feel.toml") +
                                               " --out " + dir.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("(-?[0-9.]+) deg of elevator per g"))) << r.output;
  const double de_per_g_rad = std::stod(m[1]) / 57.29578;
  ASSERT_TRUE(std::regex_search(r.output, m, std::regex("stick force per g +([0-9.]+) lbf/g"))) << r.output;
  EXPECT_NEAR(std::stod(m[1]), 8.0 + 8.0 * de_per_g_rad / -0.35, 0.06);  // printed to 3 digits
  EXPECT_NE(r.output.find("gearing -0.350 rad per full travel"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Table IX"), std::string::npos);
  EXPECT_NE(r.output.find("not confirmed"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "feel_curves.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "feel_curves.svg"));
}

TEST(FeelCommand, AScenarioWithoutFeelIsAnInputError) {
  const auto r = pheagle::testing::run_pheagle("feel " + pheagle::testing::shipped_scenario("navion_elevator_step.toml") +
                                               " --out " + pheagle::testing::empty_temp_dir("feel_none").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("a scenario with a feel_axis block"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pheagle::analysis
