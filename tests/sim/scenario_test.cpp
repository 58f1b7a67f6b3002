// Scenario files: composition from TOML, overrides, and the error for each
// kind of bad input (file, line, what was expected, what was found).
#include "app/scenario.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/simulation.h"

namespace pheagle {
namespace {

std::string load_error(const std::string& text, const std::vector<ScenarioOverride>& o = {}) {
  try {
    load_scenario_text(text, "test.toml", ".", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A first-order lag driven by a step, composed entirely in the file.
const char* kLagScenario = R"(
title = "lag"
[sim]
dt_s = 0.01
duration_s = 2
[inputs]
cmd = { type = "step", at_s = 0.5, amplitude = 2.0 }
[blocks.lag]
type = "low_pass"
tau_s = 0.25
inputs = { u = "cmd.y" }
[blocks.twice]
type = "gain"
k = 2.0
inputs = { u = "lag.y" }
[record]
signals = ["lag.y", "twice.y", "cmd.y"]
)";

TEST(Scenario, ComposesBlocksFromTheFileAndFliesThem) {
  Scenario s = load_scenario_text(kLagScenario, "test.toml", ".");
  EXPECT_EQ(s.title, "lag");
  EXPECT_EQ(s.dt_s, 0.01);
  EXPECT_EQ(s.solver, SolverKind::rk4);  // the default
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  sim.run_until(1.5);
  // y = 2 (1 - e^{-(t - 0.5)/0.25}) after the step.
  const double expected = 2 * (1 - std::exp(-(1.5 - 0.5) / 0.25));
  EXPECT_NEAR(sim.signal("lag.y").data[0], expected, 1e-3);
  EXPECT_NEAR(sim.signal("twice.y").data[0], 2 * sim.signal("lag.y").data[0], 1e-15);
  ASSERT_EQ(s.record.columns.size(), 3u);
  EXPECT_EQ(s.record.columns[0].column, "lag.y");  // port "y" is not unique: qualified
}

TEST(Scenario, OverridesChangeAnyKey) {
  Scenario s = load_scenario_text(kLagScenario, "test.toml", ".",
                                  {{"sim.dt_s", "0.005"}, {"sim.solver", "euler"}, {"blocks.twice.k", "3"}});
  EXPECT_EQ(s.dt_s, 0.005);
  EXPECT_EQ(s.solver, SolverKind::euler);
  Simulation sim(std::move(s.diagram), s.solver);
  sim.initialize();
  sim.run_until(1.0);
  EXPECT_NEAR(sim.signal("twice.y").data[0], 3 * sim.signal("lag.y").data[0], 1e-15);
}

TEST(Scenario, UnknownBlockTypeListsTheKnownOnes) {
  const std::string e = load_error("[blocks.x]\ntype = \"pdi\"\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("found \"pdi\""), std::string::npos) << e;
  EXPECT_NE(e.find("pid"), std::string::npos) << e;
}

TEST(Scenario, UnknownKeysAreErrorsEverywhere) {
  EXPECT_NE(load_error("[sim]\ndt = 0.01\n").find("unknown key 'sim.dt'"), std::string::npos);
  EXPECT_NE(load_error("[simulation]\n").find("unknown key 'simulation'"), std::string::npos);
  const std::string e = load_error("[blocks.g]\ntype = \"gain\"\nk = 1\nkk = 2\ninputs = { u = \"g.y\" }\n");
  EXPECT_NE(e.find("unknown key 'blocks.g.kk'"), std::string::npos) << e;
  EXPECT_NE(e.find("test.toml:4"), std::string::npos) << e;
}

TEST(Scenario, BadSimValuesAreRejected) {
  EXPECT_NE(load_error("[sim]\ndt_s = -1\n").find("a step between 0 and 1 s"), std::string::npos);
  EXPECT_NE(load_error("[sim]\nsolver = \"rk45\"\n").find("one of euler, ab2, rk4"), std::string::npos);
  EXPECT_NE(load_error("[sim]\nduration_s = \"ten\"\n").find("found \"ten\""), std::string::npos);
}

TEST(Scenario, WiringErrorsNameTheWire) {
  const std::string e = load_error(
      "[inputs]\ncmd = { type = \"step\", at_s = 1, amplitude = 1 }\n"
      "[blocks.g]\ntype = \"gain\"\nk = 1\ninputs = { u = \"cmd.out\" }\n");
  EXPECT_NE(e.find("test.toml:6"), std::string::npos) << e;
  EXPECT_NE(e.find("'cmd.out'"), std::string::npos) << e;
  EXPECT_NE(e.find("an output of 'cmd': y"), std::string::npos) << e;
}

TEST(Scenario, UnitMismatchIsCaughtAtLoad) {
  const std::string e = load_error(
      "[inputs]\ncmd = { type = \"step\", at_s = 1, amplitude = \"1 ft\", unit = \"ft\" }\n"
      "[blocks.g]\ntype = \"gain\"\nk = 1\nunit = \"rad\"\ninputs = { u = \"cmd.y\" }\n");
  EXPECT_NE(e.find("expected a signal in rad"), std::string::npos) << e;
  EXPECT_NE(e.find("in ft"), std::string::npos) << e;
}

TEST(Scenario, AlgebraicLoopSuggestsAUnitDelay) {
  const std::string e = load_error(
      "[blocks.a]\ntype = \"gain\"\nk = 0.5\ninputs = { u = \"b.y\" }\n"
      "[blocks.b]\ntype = \"gain\"\nk = 0.5\ninputs = { u = \"a.y\" }\n");
  EXPECT_NE(e.find("algebraic loop"), std::string::npos) << e;
  EXPECT_NE(e.find("unit_delay"), std::string::npos) << e;
}

TEST(Scenario, EveryIsOnlyForDiscreteBlocks) {
  const std::string e = load_error("[blocks.g]\ntype = \"gain\"\nk = 1\nevery = 2\ninputs = { u = \"g.y\" }\n");
  EXPECT_NE(e.find("a block with discrete states"), std::string::npos) << e;
}

TEST(Scenario, RecordingAnUnknownSignalFailsAtLoad) {
  const std::string e = load_error(std::string(kLagScenario) + "extra = [\"lag.z\"]\n");
  EXPECT_NE(e.find("lag.z"), std::string::npos) << e;
}

TEST(Scenario, OverrideSyntaxIsChecked) {
  EXPECT_THROW(parse_override("sim.dt_s"), InputError);
  EXPECT_EQ(parse_override("a.b=c=d").value, "c=d");
}

}  // namespace
}  // namespace pheagle
