// The teaching scenarios fly at 4000 ft in the SAD's air carried up there
// ([atmosphere] sad_air_at_ft = 4000, issue 15): the dynamics must be those
// of the SAD's own altitude, 2.153 ft. The reference is the same elevator
// step flown from the SAD altitude in the SAD's own atmosphere (the default
// with no [atmosphere] table), told to fly on through the ground there.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

constexpr const char* kElevatorStep =
    "[sim]\nduration_s = 30\nstop_below_ground = false\n[aircraft]\nsad = \"navion.sad\"\n"
    "[inputs]\nelevator = { type = \"step\", at_s = 1, amplitude = \"-2 deg\" }\n";

struct History {
  std::vector<double> alpha, q, theta, alt, rho;
};

History fly(const std::string& extra) {
  Scenario s = load_scenario_text(std::string(kElevatorStep) + extra, "elevator_step.toml", ".");
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  History h;
  auto keep = [&] {
    h.alpha.push_back(sim.signal("aircraft.alpha_rad").data[0]);
    h.q.push_back(sim.signal("aircraft.q_radps").data[0]);
    h.theta.push_back(sim.signal("aircraft.theta_rad").data[0]);
    h.alt.push_back(sim.signal("aircraft.alt_ft").data[0]);
    h.rho.push_back(sim.signal("atmosphere.density_slugft3").data[0]);
  };
  keep();
  while (sim.time_s() < 30 - 1e-9) {
    EXPECT_TRUE(sim.step());
    keep();
  }
  return h;
}

TEST(SadAirCarriedUp, TheResponseAt4000FtIsTheResponseAtTheSadAltitude) {
  const History sad = fly("");
  const History up = fly("[initial]\nalt_ft = 4000\n[atmosphere]\nsad_air_at_ft = 4000\n");
  ASSERT_EQ(sad.alpha.size(), 3001u);
  ASSERT_EQ(up.alpha.size(), sad.alpha.size());
  // The SAD file's density (navion.sad entry 2) at the start, in both.
  EXPECT_NEAR(sad.rho[0], 0.00237254, 5e-9);
  EXPECT_NEAR(up.rho[0], sad.rho[0], 1e-15);
  double d_alpha = 0, d_q = 0, d_theta = 0, d_climb = 0, peak_q = 0, d_rho = 0;
  for (size_t k = 0; k < sad.alpha.size(); ++k) {
    d_alpha = std::max(d_alpha, std::abs(up.alpha[k] - sad.alpha[k]));
    d_q = std::max(d_q, std::abs(up.q[k] - sad.q[k]));
    d_theta = std::max(d_theta, std::abs(up.theta[k] - sad.theta[k]));
    d_climb = std::max(d_climb, std::abs((up.alt[k] - 4000) - (sad.alt[k] - 2.153)));
    d_rho = std::max(d_rho, std::abs(up.rho[k] - sad.rho[k]) / sad.rho[k]);
    peak_q = std::max(peak_q, std::abs(sad.q[k]));
  }
  EXPECT_GT(peak_q, 0.01);  // the step really excites the short period
  EXPECT_LT(d_alpha, 1e-9);
  EXPECT_LT(d_q, 1e-9);
  EXPECT_LT(d_theta, 1e-9);
  EXPECT_LT(d_climb, 1e-6);  // the same climb, 3997.847 ft higher
  EXPECT_LT(d_rho, 1e-12);
}

TEST(SadAirCarriedUp, WithoutItTheSameStartAt4000FtIsNotTheSadsFlight) {
  // The standard 1976 air at 4000 ft is 11 % thinner than the SAD's: the
  // check above would fail without the carried-up air.
  const History sad = fly("");
  const History thin = fly("[initial]\nalt_ft = 4000\n[atmosphere]\nsea_level_temperature_K = 288.15\n");
  EXPECT_NEAR(thin.rho[0] / sad.rho[0], 0.0021109 / 0.0023769, 0.002);  // 1976 tables, 4000 ft and sea level
  double d_q = 0;
  for (size_t k = 0; k < sad.q.size(); ++k) d_q = std::max(d_q, std::abs(thin.q[k] - sad.q[k]));
  EXPECT_GT(d_q, 1e-3);
}

TEST(SadAirCarriedUp, ItStandsAloneInTheTable) {
  try {
    load_scenario_text(std::string(kElevatorStep) + "[atmosphere]\nsad_air_at_ft = 4000\nsea_level_temperature_K = 290\n",
                       "s.toml", ".");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sad_air_at_ft alone"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pheagle
