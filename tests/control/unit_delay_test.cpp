#include <gtest/gtest.h>

#include <cmath>

#include "control_test_util.h"
#include "app/scenario.h"

namespace pheagle::test {
namespace {

double f(double t) { return std::sin(3.0 * t) + t * t; }

TEST(UnitDelay, ShiftsByExactlyOneStep) {
  Rig rig;
  rig.source("src", f);
  rig.add("unit_delay", "d", "initial = -7.0\n");
  rig.connect("d", "u", "src.y");
  Simulation& sim = rig.build();
  EXPECT_EQ(rig.y("d.y"), -7.0);
  for (long k = 1; k <= 50; ++k) {
    sim.step();
    ASSERT_EQ(rig.y("d.y"), f(static_cast<double>(k - 1) * 0.01)) << "step " << k;
  }
}

TEST(UnitDelay, IsNotFeedthroughSoItBreaksAlgebraicLoops) {
  // x_{k+1} = 0.5 x_k + 1 through a sum and a delay: x_k = 2 - 2 (0.5)^k.
  Rig rig;
  rig.add("constant", "one", "value = 1.0\n");
  rig.add("gain", "half", "k = 0.5\n");
  rig.add("sum", "s", "signs = \"++\"\n");
  rig.add("unit_delay", "d", "");
  rig.connect("s", "u1", "one.y");
  rig.connect("s", "u2", "half.y");
  rig.connect("half", "u", "d.y");
  rig.connect("d", "u", "s.y");
  Simulation& sim = rig.build();
  EXPECT_FALSE(sim.diagram().find_block("d")->inputs()[0].feedthrough);
  for (int k = 0; k <= 20; ++k) {
    ASSERT_DOUBLE_EQ(rig.y("d.y"), 2.0 - 2.0 * std::pow(0.5, k));
    sim.step();
  }
}

TEST(UnitDelay, VectorInitialAndMultiRateEvery) {
  // A ramp y = t from an integrator (pid with ki = 1 only), sampled every 3 steps.
  const std::string text =
      "[sim]\ndt_s = 0.01\n"
      "[blocks.one]\ntype = \"constant\"\nvalue = 1.0\n"
      "[blocks.ramp]\ntype = \"pid\"\nkp = 0.0\nki = 1.0\ninputs = { u = \"one.y\" }\n"
      "[blocks.d]\ntype = \"unit_delay\"\nevery = 3\ninitial = 0.25\ninputs = { u = \"ramp.y\" }\n";
  Scenario sc = load_scenario_text(text, "every.toml", ".");
  Simulation sim(std::move(sc.diagram), SolverKind::rk4);
  sim.initialize();
  EXPECT_EQ(sim.signal("d.y").data[0], 0.25);
  // z^-1 at the slow rate: the sample taken at step 3j is output for the
  // whole next sample period, steps 3(j+1) .. 3(j+1)+2 (zero-order hold).
  for (long k = 1; k <= 30; ++k) {
    sim.step();
    const double expect = k < 3 ? 0.25 : static_cast<double>(3 * (k / 3 - 1)) * 0.01;
    ASSERT_NEAR(sim.signal("d.y").data[0], expect, 1e-12) << k;
  }
}

TEST(UnitDelay, BadInput) {
  EXPECT_LOAD_ERROR("unit_delay", "initial = [1.0, 2.0]\nsize = 3\n", 1, "initial", "3 numbers",
                    "[ 1.0, 2.0 ]");
  EXPECT_LOAD_ERROR("unit_delay", "initial = []\n", 1, "initial", "at least one value", "[]");
  EXPECT_LOAD_ERROR("unit_delay", "initial = \"3 deg\"\nunit = \"ft\"\n", 1, "initial", "ft",
                    "3 deg");
}

}  // namespace
}  // namespace pheagle::test
