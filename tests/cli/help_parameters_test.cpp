// `pheagle help TYPE` gives every parameter of every registered block a
// unit ("1" = dimensionless or in the joined signals' units) and a default
// or "required" (issue 15, item 5), found from the code by building the
// example without the key (cli/param_defaults.h). A few defaults are checked
// against what their sources say: the 1976 standard atmosphere's sea level,
// a PID that is proportional with unit gain and no limits by default.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "app/all_blocks.h"
#include "app/scenario.h"
#include "sim/simulation.h"
#include "support/run_pheagle.h"

namespace pheagle {
namespace {

using testing::run_pheagle;

struct ParamLine {
  std::string unit, rest;
};

// name -> (unit, the text after it) from the help's "Parameters:" section.
std::map<std::string, ParamLine> parameters(const std::string& help) {
  std::map<std::string, ParamLine> out;
  std::istringstream in(help);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line == "Parameters:") {
      inside = true;
      continue;
    }
    if (!inside) continue;
    if (line.empty() || line[0] != ' ') break;
    if (line.find("(none declared)") != std::string::npos) break;
    std::istringstream words(line);
    std::string name, unit;
    words >> name >> unit;
    std::string rest;
    std::getline(words, rest);
    out[name] = {unit, rest};
  }
  return out;
}

TEST(HelpParameters, EveryParameterOfEveryBlockHasAUnitAndADefaultOrRequired) {
  int blocks = 0, params = 0;
  for (const BlockType* t : all_blocks().all()) {
    SCOPED_TRACE(t->type);
    const auto r = run_pheagle("help " + t->type);
    ASSERT_EQ(r.code, 0) << r.output;
    ++blocks;
    for (const auto& [name, p] : parameters(r.output)) {
      ++params;
      EXPECT_FALSE(p.unit.empty()) << name;
      EXPECT_TRUE(p.rest.find(" default ") == 0 || p.rest.find(" default ") != std::string::npos ||
                  p.rest.find("required") != std::string::npos || p.rest.find("derived") != std::string::npos)
          << name << ":" << p.rest;
      EXPECT_EQ(p.unit.find("default"), std::string::npos) << name << ": no unit column";
    }
  }
  EXPECT_GE(blocks, 30);
  EXPECT_GE(params, 100);
}

TEST(HelpParameters, DefaultsAreTheCodesOwnAndMatchTheirSources) {
  const auto atm = parameters(run_pheagle("help atmosphere").output);
  EXPECT_EQ(atm.at("sea_level_temperature_K").unit, "K");
  EXPECT_NE(atm.at("sea_level_temperature_K").rest.find("default 288.15"), std::string::npos);  // US76 T0
  EXPECT_NE(atm.at("sea_level_pressure_Pa").rest.find("default 101325"), std::string::npos);    // US76 p0
  EXPECT_NE(atm.at("alt_offset_ft").rest.find("default 0"), std::string::npos);
  const auto pid = parameters(run_pheagle("help pid").output);
  EXPECT_NE(pid.at("kp").rest.find("default 1 "), std::string::npos) << pid.at("kp").rest;
  EXPECT_NE(pid.at("y_min").rest.find("default -inf"), std::string::npos) << pid.at("y_min").rest;
  EXPECT_NE(pid.at("y_max").rest.find("default inf"), std::string::npos) << pid.at("y_max").rest;
  EXPECT_EQ(pid.at("y_min").unit, "rad");
  const auto watch = parameters(run_pheagle("help below_ground").output);
  EXPECT_EQ(watch.at("ground_alt_ft").unit, "ft");
  EXPECT_NE(watch.at("ground_alt_ft").rest.find("default 0"), std::string::npos);
}

TEST(HelpParameters, PidLimitsWithAnAngleUnitAndNoUnitKeyMakeAPidInRad) {
  Scenario s = load_scenario_text(
      "[inputs]\ne = { type = \"step\", at_s = 0, amplitude = \"1 deg\", unit = \"rad\" }\n"
      "[blocks.pid]\ntype = \"pid\"\nkp = 100\ny_min = \"-25 deg\"\ny_max = \"25 deg\"\ninputs = { u = \"e.y\" }\n",
      "pid.toml", ".");
  const Block* b = s.diagram->find_block("pid");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->outputs()[0].unit, "rad");
  Simulation sim(s.diagram, s.solver);
  sim.initialize();
  sim.step();
  // 100 x 1 deg = 100 deg, held at the 25 deg limit: 25 pi / 180 rad.
  EXPECT_NEAR(sim.signal("pid.y").data[0], 25 * M_PI / 180, 1e-12);
}

}  // namespace
}  // namespace pheagle
