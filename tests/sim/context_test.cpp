// What the diagram/context split buys (issue 11): a snapshot is a context
// (states, live parameters, AB2 history, random streams) and the run goes on
// bit for bit; scratch contexts leave the live one untouched; one built
// diagram runs on several threads, each run bit for bit the serial one; a
// non-finite stage undoes the whole step; feedthrough declared per
// (input, output) pair makes no false algebraic loop.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>

#include "sim/diagram.h"
#include "sim/simulation.h"
#include "test_blocks.h"

namespace pheagle {
namespace {

using testing::Delay;
using testing::FirstOrder;
using testing::Oscillator;
using testing::RandomWalk;
using testing::TestGain;
using testing::TwoPaths;

// A diagram with every kind of run state: continuous (first order, walk),
// discrete (delay), a tunable parameter (the decay rate, the gain) and a
// random stream.
std::shared_ptr<const Diagram> rich_diagram() {
  DiagramBuilder b;
  b.add(std::make_unique<FirstOrder>("lag", 1.0, 2.0, 1.0));
  b.add(std::make_unique<RandomWalk>("walk", 0.5));
  b.add(std::make_unique<TestGain>("k", 0.25));
  b.add(std::make_unique<Delay>("z"));
  b.connect("lag", "u", "k.y");
  b.connect("k", "u", "walk.y");
  b.connect("z", "u", "lag.y");
  return std::shared_ptr<const Diagram>(b.build(0.01));
}

bool bitwise_equal(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<double> trajectory(Simulation& sim, int steps) {
  std::vector<double> out;
  for (int n = 0; n < steps; ++n) {
    EXPECT_TRUE(sim.step());
    out.push_back(sim.signal("lag.y").data[0]);
    out.push_back(sim.signal("walk.y").data[0]);
    out.push_back(sim.signal("z.y").data[0]);
  }
  return out;
}

void expect_same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(bitwise_equal(a[i], b[i])) << "element " << i << ": " << a[i] << " vs " << b[i];
}

TEST(Context, ASnapshotCarriesLiveParametersAb2HistoryAndRandomStateBitForBit) {
  const auto d = rich_diagram();
  Simulation sim(d, SolverKind::ab2, 42);
  sim.initialize();
  sim.run_until(0.5);
  const double a = 3.0, k = -2.0;
  sim.set_param("lag", "a", std::span<const double>(&a, 1));  // tuned live, then saved
  sim.set_param("k", "k", std::span<const double>(&k, 1));
  sim.reevaluate();
  const auto snap = sim.save();
  const std::vector<double> first = trajectory(sim, 70);

  // Meanwhile the run goes elsewhere: other parameters, more random draws.
  const double a2 = 0.1;
  sim.set_param("lag", "a", std::span<const double>(&a2, 1));
  trajectory(sim, 33);

  sim.restore(*snap);
  EXPECT_EQ(sim.param("lag", "a")[0], 3.0);
  EXPECT_EQ(sim.param("k", "k")[0], -2.0);
  EXPECT_TRUE(sim.context().history_valid);
  expect_same_bits(trajectory(sim, 70), first);

  // And the same as a run never interrupted, tuned at the same step.
  Simulation straight(d, SolverKind::ab2, 42);
  straight.initialize();
  straight.run_until(0.5);
  straight.set_param("lag", "a", std::span<const double>(&a, 1));
  straight.set_param("k", "k", std::span<const double>(&k, 1));
  straight.reevaluate();
  expect_same_bits(trajectory(straight, 70), first);
}

TEST(Context, TheRandomStreamIsPartOfTheRunAndTheSeedChangesIt) {
  const auto d = rich_diagram();
  Simulation s1(d, SolverKind::rk4, 1), s1b(d, SolverKind::rk4, 1), s2(d, SolverKind::rk4, 2);
  for (auto* s : {&s1, &s1b, &s2}) s->initialize();
  const auto t1 = trajectory(s1, 50), t1b = trajectory(s1b, 50), t2 = trajectory(s2, 50);
  expect_same_bits(t1, t1b);
  EXPECT_NE(t1[1 + 3 * 49], t2[1 + 3 * 49]) << "another seed, another walk";
  // Without the stream in the snapshot a restore would draw new numbers.
  s1.initialize();
  trajectory(s1, 10);
  const auto snap = s1.save();
  const auto a = trajectory(s1, 20);
  s1.restore(*snap);
  expect_same_bits(trajectory(s1, 20), a);
}

TEST(Context, AScratchContextLeavesTheLiveRunUntouched) {
  const auto d = rich_diagram();
  Simulation sim(d, SolverKind::rk4, 7);
  sim.initialize();
  sim.run_until(0.3);
  const auto before = sim.save();
  // What trim and linearization do: copy the run, perturb, evaluate.
  auto scratch = d->make_context(7);
  scratch->copy_run_from(sim.context());
  const double k = 100.0;
  d->set_param(*scratch, "k", "k", std::span<const double>(&k, 1));
  scratch->x[0] += 1.0;
  d->evaluate(*scratch, 0.3, scratch->x.data(), scratch->f.data(), true);
  d->update_discrete(*scratch, 0.3, scratch->step_index);
  EXPECT_FALSE(scratch->same_run_as(sim.context()));
  EXPECT_TRUE(sim.context().same_run_as(*before)) << "the live context changed";
}

TEST(Context, OneDiagramRunsOnSeveralThreadsEachBitForBitItsSerialRun) {
  const auto d = rich_diagram();
  constexpr int kRuns = 4;
  auto run = [&](int i) {
    Simulation sim(d, i % 2 ? SolverKind::rk4 : SolverKind::ab2, static_cast<std::uint64_t>(100 + i));
    sim.initialize();
    const double k = 0.1 * (i + 1);
    sim.set_param("k", "k", std::span<const double>(&k, 1));
    sim.reevaluate();
    return trajectory(sim, 2000);
  };
  std::vector<std::vector<double>> serial, parallel(kRuns);
  for (int i = 0; i < kRuns; ++i) serial.push_back(run(i));
  std::vector<std::thread> threads;
  for (int i = 0; i < kRuns; ++i) threads.emplace_back([&, i] { parallel[static_cast<size_t>(i)] = run(i); });
  for (auto& t : threads) t.join();
  for (int i = 0; i < kRuns; ++i) expect_same_bits(parallel[static_cast<size_t>(i)], serial[static_cast<size_t>(i)]);
  EXPECT_NE(serial[0].back(), serial[1].back());
}

// x' = sqrt(1 - x) + 0.1: finite on every state below 1, but x crosses 1,
// and the first stage (or end-of-step evaluation) past it takes the root of
// a negative number.
class RootOfOneMinusX final : public Block {
 public:
  RootOfOneMinusX() : Block("root", "r") {
    declare_continuous_state("x", "");
    declare_discrete_state("count", "");
    y_ = declare_output("y", 1, "", false, "x");
    noise_ = declare_random_stream();
  }
  void initialize(const BlockContext&, double* x, double*) const override { x[0] = 0.0; }
  void calc_state_outputs(const BlockContext& c) const override { c.out(y_)[0] = c.x()[0]; }
  void calc_derivatives(const BlockContext& c, double* xdot) const override { xdot[0] = std::sqrt(1.0 - c.x()[0]) + 0.1; }
  void calc_update(const BlockContext& c, double* xd_next) const override {
    xd_next[0] = c.xd()[0] + 1 + 0 * c.random(noise_).uniform();
  }

 private:
  OutputPort y_;
  RandomStreamSlot noise_;
};

TEST(Context, ANonFiniteStageUndoesTheWholeStep) {
  DiagramBuilder b;
  b.add(std::make_unique<RootOfOneMinusX>());
  Simulation sim(b.build(0.5), SolverKind::rk4);
  sim.initialize();
  bool ok = true;
  std::unique_ptr<Context> last_good;
  while (ok && sim.time_s() < 10) {
    last_good = sim.save();
    ok = sim.step();
  }
  ASSERT_FALSE(ok);
  EXPECT_TRUE(sim.frozen());
  EXPECT_EQ(sim.frozen_reason(), "a non-finite derivative");
  // States, discrete states, derivative, random stream: all as before the step.
  auto expected = sim.diagram().make_context();
  expected->copy_run_from(*last_good);
  expected->frozen = true;
  EXPECT_TRUE(sim.context().same_run_as(*expected));
  EXPECT_FALSE(sim.step()) << "a frozen run stays frozen";
}

TEST(Context, FeedthroughDeclaredPerPairMakesNoFalseAlgebraicLoop) {
  // y1 = u1 -> gain -> u2 -> y2: a loop through the block at block level,
  // no loop at port level (y1 does not read u2).
  auto build = [](bool pairs) {
    DiagramBuilder b;
    b.add(std::make_unique<TwoPaths>("two", pairs));
    b.add(std::make_unique<TestGain>("g", 3.0));
    b.add(std::make_unique<testing::Clock>("c", ""));
    b.connect("two", "u1", "c.t");
    b.connect("g", "u", "two.y1");
    b.connect("two", "u2", "g.y");
    return b.build(0.1);
  };
  EXPECT_THROW(build(false), InputError);
  Simulation sim(build(true), SolverKind::euler);
  sim.initialize();
  sim.run_until(0.7);
  EXPECT_DOUBLE_EQ(sim.signal("two.y1").data[0], 0.7);
  EXPECT_DOUBLE_EQ(sim.signal("two.y2").data[0], 2.1);
}

TEST(Context, DeclaredQuaternionsAreRenormalizedAfterEachStep) {
  // q' = 0.5 * q (grows its norm); the framework keeps |q| = 1.
  class Grow final : public Block {
   public:
    Grow() : Block("grow", "q") { declare_quaternion_state(""); }
    void initialize(const BlockContext&, double* x, double*) const override { x[0] = 1; }
    void calc_derivatives(const BlockContext& c, double* xdot) const override {
      for (int i = 0; i < 4; ++i) xdot[i] = 0.5 * c.x()[i] + (i == 2 ? 0.3 : 0.0);
    }
  };
  DiagramBuilder b;
  b.add(std::make_unique<Grow>());
  auto d = b.build(0.01);
  ASSERT_EQ(d->quaternion_offsets().size(), 1u);
  EXPECT_EQ(d->continuous_state_names()[0], "q.q0");
  Simulation sim(std::move(d), SolverKind::rk4);
  sim.initialize();
  sim.run_until(1.0);
  const auto x = sim.x();
  EXPECT_NEAR(x[0] * x[0] + x[1] * x[1] + x[2] * x[2] + x[3] * x[3], 1.0, 1e-15);
  EXPECT_GT(x[2], 0.1);
}

}  // namespace
}  // namespace pheagle
