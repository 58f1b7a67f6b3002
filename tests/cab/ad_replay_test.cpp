// A/D replay from a CSV of channel voltages through the simulated card and
// the full scan: the voltages of the file, interpolated, come back as the
// engineering values the channel math gives; a missing column is bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cab/ad_replay.h"
#include "cab/cab_cards.h"
#include "cab/cab_cycle.h"
#include "cab/cab_file.h"
#include "cab/cab_test_files.h"
#include "cab/sim_cab_cards.h"
#include "sim/input_error.h"
#include "support/allocation_counter.h"

namespace pheagle::cab {
namespace {

using test::TempDir;

// Channel c at row r: c / 4 - 2 + r volts; rows at 0, 1 and 2 s.
std::filesystem::path write_csv(const TempDir& d) {
  return test::write_ad_csv(d.path / "ad.csv", 3, [](int r, int c) { return c / 4.0 - 2.0 + r; });
}

TEST(AdReplay, DrivesTheSimulatedInputsInterpolatedAndHeld) {
  TempDir d("ad_replay");
  AdReplay replay(write_csv(d));
  SimCabCards cards;
  replay.apply(0.5, cards);
  EXPECT_DOUBLE_EQ(cards.ad_input(0), -1.5);
  EXPECT_DOUBLE_EQ(cards.ad_input(15), 15 / 4.0 - 1.5);
  replay.apply(9.0, cards);  // after the last row: held
  EXPECT_DOUBLE_EQ(cards.ad_input(8), 2.0);
  replay.apply(-1.0, cards);  // before the first: held
  EXPECT_DOUBLE_EQ(cards.ad_input(8), 0.0);
  EXPECT_DOUBLE_EQ(replay.end_s(), 2.0);
}

TEST(AdReplay, ThroughTheFullScanToEngineeringValues) {
  TempDir d("ad_replay");
  AdReplay replay(write_csv(d));
  const CabDefinition def = load_cab_file(default_cab_file());
  auto cards = open_sim_cards(def);
  CabCycle cycle(def, 0.01, cards->ad(), cards->da(0), cards->da(1));
  const DaValues rest = rest_values(def);
  replay.apply(1.5, *cards->sim());
  pheagle::testing::AllocationCounter counter;
  const CabScan& s = cycle.run(rest);
  EXPECT_EQ(counter.count(), 0u);
  // Pitch stick (channel 2): 0.5 - 2 + 1.5 = 0 V -> 0; right throttle
  // (channel 0): -0.5 V -> 0.45; roll (channel 7, negated): 1.25 V -> -0.25.
  constexpr double count_V = 10.0 / 4095.0;
  EXPECT_NEAR(s.ad_value[2], 0.0, count_V);
  EXPECT_NEAR(s.ad_value[0], 0.45, count_V);
  EXPECT_NEAR(s.ad_value[7], -0.25, count_V);
}

TEST(AdReplay, AMissingColumnIsBadInput) {
  TempDir d("ad_replay");
  const auto file = d.path / "short.csv";
  std::ofstream(file) << "time_s,ad0_V,ad1_V\n0,1,2\n";
  try {
    AdReplay replay(file);
    FAIL() << "loaded a file without ad2_V";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ad2_V"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("short.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pheagle::cab
