// One full scan of the shipped cab on the simulated cards: inputs set as
// voltages come back as engineering values, gauge values come out as the
// voltages the thesis's tables give, the force channels stay at 0 V, a dead
// card is bounded and counted, and the scan allocates nothing.
#include <gtest/gtest.h>

#include "cab/cab_cards.h"
#include "cab/cab_cycle.h"
#include "cab/cab_file.h"
#include "cab/channel_math.h"
#include "cab/sim_cab_cards.h"
#include "support/allocation_counter.h"

namespace pheagle::cab {
namespace {

constexpr double kCount12_V = 10.0 / 4095.0;

struct SimCab {
  CabDefinition def = load_cab_file(default_cab_file());
  std::unique_ptr<CabCards> cards = open_sim_cards(def);
  SimCabCards& sim = *cards->sim();
  CabCycle cycle{def, 0.01, cards->ad(), cards->da(0), cards->da(1)};
  DaValues values = rest_values(def);

  double& value(const char* gauge) { return values[static_cast<std::size_t>(def.da_index(gauge))]; }
  double out_V(const char* gauge) const {
    const DaChannel& ch = def.da_channels[static_cast<std::size_t>(def.da_index(gauge))];
    return sim.da_output(ch.card, ch.channel);
  }
  double ad(const CabScan& s, const char* name) const { return s.ad_value[static_cast<std::size_t>(def.ad_index(name))]; }
};

TEST(CabCycle, InputsComeBackScaledNegatedAndFresh) {
  SimCab cab;
  cab.sim.set_ad_input(0, 5.0);    // right throttle full
  cab.sim.set_ad_input(2, 2.5);    // pitch stick half back
  cab.sim.set_ad_input(7, 2.5);    // roll: negated
  cab.sim.set_ad_input(12, -5.0);  // rudder: negated
  const CabScan& s = cab.cycle.run(cab.values);
  EXPECT_TRUE(s.all_fresh);
  EXPECT_EQ(s.ad_faults, 0u);
  EXPECT_DOUBLE_EQ(cab.ad(s, "right_throttle_nd"), 1.0);
  EXPECT_NEAR(cab.ad(s, "pitch_command_nd"), 0.5, kCount12_V);
  EXPECT_NEAR(cab.ad(s, "roll_command_nd"), -0.5, kCount12_V);
  EXPECT_DOUBLE_EQ(cab.ad(s, "yaw_command_nd"), 1.0);
  EXPECT_EQ(s.ad[2].counts, 3071u);
}

TEST(CabCycle, SmoothingFollowsTheCutoffAtTheStep) {
  SimCab cab;
  cab.cycle.run(cab.values);  // primes every filter at 0 V
  cab.sim.set_ad_input(2, 5.0);
  const double a = smoothing_alpha(cab.def.ad_channels[2].smoothing_cutoff_Hz, 0.01);
  EXPECT_NEAR(a, 0.1154, 1e-4);  // the thesis's 0.4 at 24 Hz, at 100 Hz
  double expected = cab.ad(cab.cycle.last(), "pitch_command_nd");
  for (int k = 0; k < 20; ++k) {
    expected += a * (1.0 - expected);
    EXPECT_NEAR(cab.ad(cab.cycle.run(cab.values), "pitch_command_nd"), expected, 1e-12);
  }
}

TEST(CabCycle, GaugesDriveTheirVoltsAndForcesStayAtZero) {
  SimCab cab;
  cab.value("airspeed") = 350.0;       // mid-scale: 0 V
  cab.value("altimeter") = 45000.0;    // 3/4: +2.5 V
  cab.value("sideslip") = 7.5;         // reversed: -2.5 V
  cab.value("vertical_speed") = 1500;  // square root: +2.5 V
  cab.value("left_rpm") = 200;         // reversed, clamps at its 110 % end: -5 V
  cab.value("pitch_force") = 1.0;      // not driven yet: 0 V
  cab.value("yaw_force") = -1.0;
  cab.cycle.run(cab.values);
  constexpr double k16 = 10.0 / 65535.0;
  EXPECT_NEAR(cab.out_V("airspeed"), 0.0, k16);
  EXPECT_NEAR(cab.out_V("altimeter"), 2.5, k16);
  EXPECT_NEAR(cab.out_V("sideslip"), -2.5, k16);
  EXPECT_NEAR(cab.out_V("vertical_speed"), 2.5, k16);
  EXPECT_NEAR(cab.out_V("left_rpm"), -5.0, k16);
  EXPECT_NEAR(cab.out_V("pitch_force"), 0.0, kCount12_V / 2);
  EXPECT_NEAR(cab.out_V("yaw_force"), 0.0, kCount12_V / 2);
  EXPECT_NEAR(cab.out_V("roll_force"), 0.0, kCount12_V / 2);
  // A rest value: the internal pressure gauge at 1 psi, its -5 V end.
  EXPECT_NEAR(cab.out_V("internal_pressure"), -5.0, kCount12_V);
}

TEST(CabCycle, DeadAdCardHoldsValuesAndCountsOneFaultPerChannel) {
  SimCab cab;
  cab.sim.set_ad_input(2, 5.0);
  for (int k = 0; k < 200; ++k) cab.cycle.run(cab.values);
  const double held = cab.ad(cab.cycle.last(), "pitch_command_nd");
  cab.sim.set_ad_dead(true);
  cab.sim.set_ad_input(2, -5.0);
  const CabScan& s = cab.cycle.run(cab.values);
  EXPECT_FALSE(s.all_fresh);
  EXPECT_EQ(s.ad_faults, 16u);
  EXPECT_DOUBLE_EQ(cab.ad(s, "pitch_command_nd"), held);
}

TEST(CabCycle, AScanAllocatesNothing) {
  SimCab cab;
  cab.cycle.run(cab.values);
  pheagle::testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) {
    cab.sim.set_ad_input(k % 16, 0.01 * k);
    cab.value("airspeed") = k;
    cab.cycle.run(cab.values);
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace pheagle::cab
