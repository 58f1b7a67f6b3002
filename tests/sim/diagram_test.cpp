// Wiring, ordering and validation of the diagram builder.
#include "sim/diagram.h"

#include <gtest/gtest.h>

#include "sim/simulation.h"
#include "test_blocks.h"

namespace pheagle {
namespace {

// A signal's element in one context.
double value(const Diagram& d, const Context& c, const std::string& name, int i = 0) {
  return c.signals[static_cast<size_t>(d.find_signal(name).offset + i)];
}

using testing::Clock;
using testing::Delay;
using testing::FirstOrder;
using testing::TestGain;

std::string build_error(DiagramBuilder& b) {
  try {
    b.build(0.01);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Diagram, DirectPhasesRunInDependencyOrderWhateverTheDeclarationOrder) {
  // g2 reads g1 reads the clock; declared backwards.
  DiagramBuilder b;
  b.add(std::make_unique<TestGain>("g2", 3.0));
  b.add(std::make_unique<TestGain>("g1", 2.0));
  b.add(std::make_unique<Clock>("clock", ""));
  b.connect("g2", "u", "g1.y");
  b.connect("g1", "u", "clock.t");
  auto d = b.build(0.1);
  const auto order = d->evaluation_order();
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[1], "g1 (direct outputs)");
  EXPECT_EQ(order[2], "g2 (direct outputs)");
  auto c = d->make_context();
  d->evaluate(*c, 1.5, c->x.data(), c->f.data(), true);
  EXPECT_DOUBLE_EQ(value(*d, *c, "g2.y"), 1.5 * 2.0 * 3.0);
}

TEST(Diagram, AlgebraicLoopIsRejectedNamingTheLoopAndTheFix) {
  DiagramBuilder b;
  b.add(std::make_unique<TestGain>("a", 0.5));
  b.add(std::make_unique<TestGain>("b", 0.5));
  b.connect("a", "u", "b.y");
  b.connect("b", "u", "a.y");
  const std::string e = build_error(b);
  EXPECT_NE(e.find("algebraic loop"), std::string::npos) << e;
  EXPECT_NE(e.find("a.y -> b.u"), std::string::npos) << e;
  EXPECT_NE(e.find("b.y -> a.u"), std::string::npos) << e;
  EXPECT_NE(e.find("unit_delay"), std::string::npos) << e;
}

TEST(Diagram, LoopThroughAStateOutputIsNotAlgebraic) {
  // x' = -x + u, u = -2 y: a feedback loop closed through a state.
  DiagramBuilder b;
  b.add(std::make_unique<FirstOrder>("plant", 1.0, 1.0, 1.0));
  b.add(std::make_unique<TestGain>("k", -2.0));
  b.connect("plant", "u", "k.y");
  b.connect("k", "u", "plant.y");
  Simulation sim(b.build(0.001), SolverKind::rk4);
  sim.initialize();
  sim.run_until(1.0);
  // Closed loop x' = -3 x.
  EXPECT_NEAR(sim.signal("plant.y").data[0], std::exp(-3.0), 1e-9);
}

TEST(Diagram, LoopBrokenByAUnitDelayBuilds) {
  DiagramBuilder b;
  b.add(std::make_unique<TestGain>("a", 0.5));
  b.add(std::make_unique<Delay>("z"));
  b.connect("a", "u", "z.y");
  b.connect("z", "u", "a.y");
  EXPECT_NO_THROW(b.build(0.01));
}

TEST(Diagram, UnknownBlockPortAndSignalAreReported) {
  {
    DiagramBuilder b;
    b.add(std::make_unique<TestGain>("g", 1.0));
    b.connect("g", "u", "nowhere.y", SourcePlace{"s.toml", 7, 3});
    const std::string e = build_error(b);
    EXPECT_NE(e.find("s.toml:7:3"), std::string::npos) << e;
    EXPECT_NE(e.find("no block 'nowhere'"), std::string::npos) << e;
  }
  {
    DiagramBuilder b;
    b.add(std::make_unique<TestGain>("g", 1.0));
    b.add(std::make_unique<Clock>("c", ""));
    b.connect("g", "u", "c.time");
    const std::string e = build_error(b);
    EXPECT_NE(e.find("an output of 'c': t"), std::string::npos) << e;
  }
  {
    DiagramBuilder b;
    b.add(std::make_unique<TestGain>("g", 1.0));
    b.add(std::make_unique<Clock>("c", ""));
    b.connect("g", "input", "c.t");
    const std::string e = build_error(b);
    EXPECT_NE(e.find("an input named one of: u"), std::string::npos) << e;
  }
}

TEST(Diagram, SizeAndUnitMismatchesAreReported) {
  {
    DiagramBuilder b;
    b.add(std::make_unique<TestGain>("g", 1.0));
    b.add(std::make_unique<Clock>("c", "", 3));
    b.connect("g", "u", "c.t");
    const std::string e = build_error(b);
    EXPECT_NE(e.find("expected a signal of size 1"), std::string::npos) << e;
    EXPECT_NE(e.find("found 'c.t' of size 3"), std::string::npos) << e;
  }
  {
    DiagramBuilder b;
    b.add(std::make_unique<TestGain>("g", 1.0, "rad"));
    b.add(std::make_unique<Clock>("c", "ft"));
    b.connect("g", "u", "c.t");
    const std::string e = build_error(b);
    EXPECT_NE(e.find("expected a signal in rad"), std::string::npos) << e;
    EXPECT_NE(e.find("in ft"), std::string::npos) << e;
  }
}

TEST(Diagram, ElementSelectionReadsThePartOfAVector) {
  DiagramBuilder b;
  b.add(std::make_unique<TestGain>("g", 10.0));
  b.add(std::make_unique<Clock>("c", "", 3));  // (t, t+1, t+2)
  b.connect("g", "u", "c.t[2]");
  auto d = b.build(0.01);
  auto c = d->make_context();
  d->evaluate(*c, 0.5, c->x.data(), c->f.data(), true);
  EXPECT_DOUBLE_EQ(value(*d, *c, "g.y"), 25.0);
  EXPECT_DOUBLE_EQ(value(*d, *c, "c.t[1:3]", 1), 2.5);
  EXPECT_EQ(d->find_signal("c.t[1:3]").size, 2);
  DiagramBuilder b2;
  b2.add(std::make_unique<TestGain>("g", 10.0));
  b2.add(std::make_unique<Clock>("c", "", 3));
  b2.connect("g", "u", "c.t[3]");
  EXPECT_NE(build_error(b2).find("elements within 0..2"), std::string::npos);
}

TEST(Diagram, UnconnectedRequiredInputIsAnErrorAndOptionalReadsZero) {
  DiagramBuilder b;
  b.add(std::make_unique<TestGain>("g", 1.0), SourcePlace{"x.toml", 4, 1});
  const std::string e = build_error(b);
  EXPECT_NE(e.find("x.toml:4:1"), std::string::npos) << e;
  EXPECT_NE(e.find("nothing connected"), std::string::npos) << e;

  DiagramBuilder b2;
  b2.add(std::make_unique<FirstOrder>("p", 0.0, 2.0, 5.0));  // u optional
  Simulation sim(b2.build(0.1), SolverKind::euler);
  sim.initialize();
  sim.run_until(1.0);
  EXPECT_DOUBLE_EQ(sim.signal("p.y").data[0], 2.0);  // u = 0, a = 0: constant
}

TEST(Diagram, DuplicateAndMalformedNamesAreRejected) {
  DiagramBuilder b;
  b.add(std::make_unique<TestGain>("g", 1.0));
  EXPECT_THROW(b.add(std::make_unique<TestGain>("g", 1.0)), InputError);
  EXPECT_THROW(b.add(std::make_unique<TestGain>("a.b", 1.0)), InputError);
}

TEST(Diagram, DiscreteStateHoldsOverTheStepAndDelaysByOneStep) {
  DiagramBuilder b;
  b.add(std::make_unique<Clock>("c", ""));
  b.add(std::make_unique<Delay>("z"));
  b.connect("z", "u", "c.t");
  Simulation sim(b.build(0.1), SolverKind::rk4);
  sim.initialize();
  for (int k = 1; k <= 5; ++k) {
    sim.step();
    EXPECT_NEAR(sim.signal("z.y").data[0], 0.1 * (k - 1), 1e-12) << "step " << k;
  }
}

TEST(Diagram, MultiRateBlockHoldsEachSampleForItsWholePeriod) {
  // A unit delay sampled every 3 steps of 0.1 s: over [t_k, t_k+1) it
  // outputs u(t_k-1), the input one sample period earlier.
  DiagramBuilder b;
  b.add(std::make_unique<Clock>("c", ""));
  b.add(std::make_unique<Delay>("z", 3));
  b.connect("z", "u", "c.t");
  Simulation sim(b.build(0.1), SolverKind::rk4);
  sim.initialize();
  const double expected[] = {0, 0, 0, 0, 0, 0, 0.3, 0.3, 0.3, 0.6, 0.6, 0.6, 0.9};
  for (int n = 0; n < 13; ++n) {
    EXPECT_NEAR(sim.signal("z.y").data[0], expected[n], 1e-12) << "step " << n;
    sim.step();
  }
}

TEST(Diagram, TunableParametersChangeBetweenStepsFixedOnesRefuse) {
  DiagramBuilder b;
  b.add(std::make_unique<TestGain>("g", 1.0));
  b.add(std::make_unique<Clock>("c", ""));
  b.connect("g", "u", "c.t");
  auto d = b.build(0.1);
  const double k = 4.0;
  auto c = d->make_context();
  auto other = d->make_context();
  d->set_param(*c, "g", "k", std::span<const double>(&k, 1));
  d->evaluate(*c, 2.0, c->x.data(), c->f.data(), true);
  d->evaluate(*other, 2.0, other->x.data(), other->f.data(), true);
  EXPECT_DOUBLE_EQ(value(*d, *c, "g.y"), 8.0);
  EXPECT_DOUBLE_EQ(value(*d, *other, "g.y"), 2.0) << "a parameter belongs to one context";
  EXPECT_THROW(d->set_param(*c, "g", "fixed", std::span<const double>(&k, 1)), InputError);
  EXPECT_THROW(d->set_param(*c, "g", "nope", std::span<const double>(&k, 1)), InputError);
}

TEST(Diagram, StateNamesAreQualifiedByBlock) {
  DiagramBuilder b;
  b.add(std::make_unique<testing::Oscillator>("osc", 1.0));
  auto d = b.build(0.1);
  ASSERT_EQ(d->continuous_state_names().size(), 2u);
  EXPECT_EQ(d->continuous_state_names()[1], "osc.v_fps");
}

}  // namespace
}  // namespace pheagle
