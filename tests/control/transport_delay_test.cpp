#include <gtest/gtest.h>

#include <cmath>

#include "control/transport_delay.h"
#include "control_test_util.h"

namespace pheagle::test {
namespace {

double f(double t) { return std::sin(3.0 * t) + 0.5 * t; }
double tk(long k) { return static_cast<double>(k) * 0.01; }  // the Simulation's time of step k

TEST(TransportDelay, SplitsDelaysIntoSamplesDespiteRounding) {
  EXPECT_EQ(split_delay(0.1, 0.01).whole, 10);
  EXPECT_EQ(split_delay(0.1, 0.01).fraction, 0.0);
  EXPECT_EQ(split_delay(0.3, 0.1).whole, 3);  // 0.3 / 0.1 = 2.9999999999999996
  EXPECT_EQ(split_delay(0.3, 0.1).fraction, 0.0);
  EXPECT_EQ(split_delay(0.125, 0.01).whole, 12);
  EXPECT_NEAR(split_delay(0.125, 0.01).fraction, 0.5, 1e-12);
}

TEST(TransportDelay, WholeSamplesAreBitExact) {
  Rig rig;
  rig.source("src", f);
  rig.add("transport_delay", "d", "delay_s = \"100 ms\"\ninitial = 0.75\n");
  rig.connect("d", "u", "src.y");
  Simulation& sim = rig.build();
  const Block& b = *sim.diagram().find_block("d");
  EXPECT_FALSE(b.inputs()[0].feedthrough);
  EXPECT_EQ(b.num_discrete_states(), 10);  // ceil(0.1 / 0.01): u_{k-1} .. u_{k-10}
  for (long k = 0; k <= 300; ++k) {
    ASSERT_EQ(rig.y("d.y"), k < 10 ? 0.75 : f(tk(k - 10))) << "step " << k;
    sim.step();
  }
}

TEST(TransportDelay, FractionalDelayInterpolatesWithinTheBound) {
  Rig rig;
  rig.source("src", f);
  rig.source("line", [](double t) { return 2.0 - 4.0 * t; });
  rig.add("transport_delay", "d", "delay_s = 0.125\n");
  rig.add("transport_delay", "l", "delay_s = 0.125\n");
  rig.connect("d", "u", "src.y");
  rig.connect("l", "u", "line.y");
  Simulation& sim = rig.build();
  // Linear interpolation error <= h^2/8 max|u''| = 1e-4 / 8 * 9 for sin(3t).
  const double bound = 0.01 * 0.01 / 8.0 * 9.0;
  double worst = 0;
  sim.run_until(0.2);
  for (int k = 0; k < 300; ++k) {
    const double t = sim.time_s();
    worst = std::max(worst, std::abs(rig.y("d.y") - f(t - 0.125)));
    ASSERT_NEAR(rig.y("l.y"), 2.0 - 4.0 * (t - 0.125), 1e-12);  // exact for a line
    sim.step();
  }
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.05 * bound);  // it interpolates, it does not snap to a sample
}

TEST(TransportDelay, LiveChangeUsesTheHistoryAndIsClamped) {
  Rig rig;
  rig.source("src", f);
  rig.add("transport_delay", "d", "delay_s = 0.05\nmax_delay_s = 0.3\n");
  rig.connect("d", "u", "src.y");
  Simulation& sim = rig.build();
  EXPECT_EQ(sim.diagram().find_block("d")->num_discrete_states(), 30);
  sim.run_until(1.0);
  ASSERT_EQ(rig.y("d.y"), f(tk(95)));
  rig.set("d", "delay_s", {0.2});  // longer: the past is already in the buffer
  for (long k = 100; k < 150; ++k) {
    ASSERT_EQ(rig.y("d.y"), f(tk(k - 20))) << k;
    sim.step();
  }
  rig.set("d", "delay_s", {5.0});  // beyond max_delay_s: held at 0.3
  EXPECT_EQ(sim.param("d", "delay_s")[0], 0.3);
  EXPECT_EQ(rig.y("d.y"), f(tk(150 - 30)));
  rig.set("d", "delay_s", {0.0});  // not feedthrough: at least one sample
  EXPECT_EQ(rig.y("d.y"), f(tk(149)));
}

TEST(TransportDelay, ZeroDelayPassesThroughAndSubSampleIsFeedthrough) {
  Rig rig;
  rig.source("src", f);
  rig.add("transport_delay", "z", "delay_s = 0.0\n");
  rig.add("transport_delay", "h", "delay_s = 0.0025\n");
  rig.connect("z", "u", "src.y");
  rig.connect("h", "u", "src.y");
  Simulation& sim = rig.build();
  EXPECT_TRUE(sim.diagram().find_block("z")->inputs()[0].feedthrough);
  EXPECT_TRUE(sim.diagram().find_block("h")->outputs()[0].direct);
  sim.run_until(0.5);
  for (long k = 50; k < 80; ++k) {
    ASSERT_EQ(rig.y("z.y"), f(tk(k)));
    ASSERT_NEAR(rig.y("h.y"), 0.75 * f(tk(k)) + 0.25 * f(tk(k - 1)), 1e-15);
    sim.step();
  }
}

TEST(TransportDelay, SnapshotCarriesTheHistory) {
  Rig rig;
  rig.source("src", f);
  rig.add("transport_delay", "d", "delay_s = 0.2\n");
  rig.connect("d", "u", "src.y");
  Simulation& sim = rig.build();
  sim.run_until(0.5);
  const auto snap = sim.save();
  sim.run_until(0.8);
  const double later = rig.y("d.y");
  sim.restore(*snap);
  EXPECT_EQ(rig.y("d.y"), f(tk(30)));
  sim.run_until(0.8);
  EXPECT_EQ(rig.y("d.y"), later);
  EXPECT_EQ(later, f(tk(60)));
}

TEST(TransportDelay, BreaksAnAlgebraicLoopOnlyWhenAtLeastOneSample) {
  for (const char* delay : {"0.02", "0.005"}) {
    DiagramBuilder b;
    b.add(make_block("constant", "one", "value = 1.0\n"));
    b.add(make_block("sum", "s", "signs = \"+-\"\n"));
    b.add(make_block("transport_delay", "d", std::string("delay_s = ") + delay + "\n"));
    b.connect("s", "u1", "one.y");
    b.connect("s", "u2", "d.y");
    b.connect("d", "u", "s.y");
    if (std::string(delay) == "0.02")
      EXPECT_NO_THROW(b.build(0.01));
    else
      EXPECT_THROW(b.build(0.01), InputError);
  }
}

TEST(TransportDelay, BadInput) {
  EXPECT_LOAD_ERROR("transport_delay", "delay_s = -0.1\n", 1, "delay_s", "zero or more", "-0.1");
  EXPECT_LOAD_ERROR("transport_delay", "delay_s = 0.2\nmax_delay_s = 0.1\n", 2, "max_delay_s",
                    "at least delay_s", "0.1");
  EXPECT_LOAD_ERROR("transport_delay", "size = 1\n", 1, "delay_s", "a number in s", "nothing");
  EXPECT_LOAD_ERROR("transport_delay", "delay_s = 0.1\nmax_delay_s = 20000.0\n", 2, "max_delay_s",
                    "1e6 base steps", "20000");
}

}  // namespace
}  // namespace pheagle::test
