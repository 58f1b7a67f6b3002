// `pheagle run` of a 6-DOF that goes below the ground (issue 15, item 1):
// exit 5 (docs/reliability.md), the message says when and where, and the
// recording holds every row up to and including the step below the ground.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_pheagle.h"
#include "support/temp_dir.h"

namespace pheagle {
namespace {

using testing::empty_temp_dir;
using testing::run_pheagle;

// The recorded alt_ft column, row by row.
std::vector<double> alt_column(const std::filesystem::path& csv) {
  std::ifstream f(csv);
  std::string line;
  std::getline(f, line);
  int col = 0, alt = -1;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++col)
    if (name == "alt_ft") alt = col;
  EXPECT_GE(alt, 0) << line;
  std::vector<double> v;
  while (std::getline(f, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int i = 0; i <= alt; ++i) std::getline(row, cell, ',');
    v.push_back(std::stod(cell));
  }
  return v;
}

TEST(BelowGroundCli, RunStopsWithExit5AndTheRecordingEndsAtTheStepBelowTheGround) {
  const auto dir = empty_temp_dir("below_ground_cli");
  {
    std::ofstream(dir / "spiral.toml") << "[sim]\nduration_s = 30\n[aircraft]\nsad = \"navion.sad\"\n"
                                          "[inputs]\naileron = { type = \"step\", at_s = 1, amplitude = \"2 deg\" }\n";
  }
  const auto r = run_pheagle("run " + (dir / "spiral.toml").string() + " --out " + (dir / "out").string() + " -q");
  EXPECT_EQ(r.code, 5) << r.output;
  // The step tests/sim/below_ground_test.cpp finds from the free flight, and
  // the altitude the recording's last row holds.
  const std::string said = "below ground at t = 4.490 s (alt_ft = ";
  const auto at = r.output.find(said);
  ASSERT_NE(at, std::string::npos) << r.output;
  const double said_alt_ft = std::stod(r.output.substr(at + said.size()));
  EXPECT_NE(r.output.find(", ground_alt_ft = 0)", at), std::string::npos) << r.output;
  const std::vector<double> alt = alt_column(dir / "out" / "run.csv");
  ASSERT_EQ(alt.size(), 450u);  // rows at t = 0 .. 4.49 s: every step, the last one below
  EXPECT_LT(alt.back(), 0.0);
  EXPECT_NEAR(said_alt_ft, alt.back(), 1e-5 * std::abs(alt.back()) + 1e-9);
  for (size_t k = 0; k + 1 < alt.size(); ++k) ASSERT_GE(alt[k], 0.0) << "row " << k;

  // A validation run flies on: exit 0, the whole 30 s, and a warning.
  const auto on = run_pheagle("run " + (dir / "spiral.toml").string() + " --out " + (dir / "on").string() +
                              " --set sim.stop_below_ground=false");
  EXPECT_EQ(on.code, 0) << on.output;
  EXPECT_NE(on.output.find("below ground at t = 4.490 s"), std::string::npos) << on.output;
  EXPECT_NE(on.output.find("flying on"), std::string::npos) << on.output;
  EXPECT_EQ(alt_column(dir / "on" / "run.csv").size(), 3001u);
}

}  // namespace
}  // namespace pheagle
