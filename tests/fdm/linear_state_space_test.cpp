// The state_space and discrete_state_space blocks against analytic solutions:
// matrix exponential, second-order step and frequency response, the discrete
// recurrence; feedthrough decided per input/output from D; input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>
#include <vector>
#include <unsupported/Eigen/MatrixFunctions>

#include "app/all_blocks.h"
#include "fdm/state_space.h"
#include "sim/config.h"
#include "sim/diagram.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

// A test source y = f(t) (a state output: no feedthrough).
class TestSignal final : public Block {
 public:
  TestSignal(std::string name, std::function<double(double)> f)
      : Block("test_signal", std::move(name)), f_(std::move(f)) {
    y_ = declare_output("y", 1, "", false, "f(t)");
  }
  void calc_state_outputs(const BlockContext& c) const override { c.out(y_)[0] = f_(c.t_s()); }

 private:
  std::function<double(double)> f_;
  OutputPort y_;
};

// y = k u, a direct output (to close loops in tests).
class TestGain final : public Block {
 public:
  TestGain(std::string name, double k) : Block("test_gain", std::move(name)), k_(k) {
    u_ = declare_input("u", 1, "", true, "in");
    y_ = declare_output("y", 1, "", true, "k u");
  }
  void calc_direct_outputs(const BlockContext& c) const override { c.out(y_)[0] = k_ * c.in(u_)[0]; }

 private:
  double k_;
  InputPort u_;
  OutputPort y_;
};

std::unique_ptr<Block> make(const std::string& type, const std::string& name,
                            const std::string& toml, double dt_s = 0.01) {
  const Config cfg = Config::parse(toml, "test.toml");
  const BlockType* t = all_blocks().find(type);
  EXPECT_NE(t, nullptr) << type;
  LoadContext load;
  load.dt_s = dt_s;
  auto b = t->make(name, cfg, load);
  cfg.check_all_used();
  return b;
}

// The message of the InputError thrown while building `toml`, or "".
std::string error_of(const std::string& type, const std::string& toml, double dt_s = 0.01) {
  try {
    make(type, "b", toml, dt_s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kOscillator =  // wn = 2, zeta = 0.1, unit static gain
    "A = [[0, 1], [-4, -0.4]]\n"
    "B = [[0], [4]]\n"
    "C = [[1, 0]]\n";

TEST(LinearStateSpace, SecondOrderStepMatchesAnalyticFormula) {
  DiagramBuilder b;
  b.add(make("state_space", "ss", kOscillator));
  b.add(std::make_unique<TestSignal>("step", [](double) { return 1.0; }));
  b.connect("ss", "u", "step.y");
  Simulation sim(b.build(0.01), SolverKind::rk4);
  sim.initialize();
  const double wn = 2, zeta = 0.1, wd = wn * std::sqrt(1 - zeta * zeta);
  const SignalRef y = sim.signal("ss.y");
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(sim.step());
    const double t = sim.time_s();
    const double exact = 1 - std::exp(-zeta * wn * t) *
                                 (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t));
    worst = std::max(worst, std::abs(y.data[0] - exact));
  }
  EXPECT_LT(worst, 1e-7);  // RK4 at dt 0.01: global error ~ dt^4
}

TEST(LinearStateSpace, MimoResponseMatchesMatrixExponential) {
  // Three states, two inputs, nonzero x0: x(t) = e^{At} x0 + A^-1 (e^{At} - I) B u.
  const char* toml =
      "A = [[-1, 2, 0], [-2, -1, 0.5], [0, 0.3, -3]]\n"
      "B = [[1, 0], [0, 0], [0.5, 2]]\n"
      "x0 = [1, -1, 0.5]\n"
      "state_names = [\"a_ft\", \"b_ft\", \"c_ft\"]\n"
      "input_names = [\"u1\", \"u2\"]\n"
      "output_names = [\"a_ft\", \"b_ft\", \"c_ft\"]\n";
  DiagramBuilder b;
  b.add(make("state_space", "ss", toml));
  b.add(std::make_unique<TestSignal>("one", [](double) { return 0.7; }));
  b.add(std::make_unique<TestSignal>("two", [](double) { return -1.3; }));
  b.connect("ss", "u1", "one.y");
  b.connect("ss", "u2", "two.y");
  Simulation sim(b.build(0.005), SolverKind::rk4);
  sim.initialize();
  ASSERT_TRUE(sim.run_until(2.0));

  Eigen::Matrix3d A;
  A << -1, 2, 0, -2, -1, 0.5, 0, 0.3, -3;
  Eigen::Matrix<double, 3, 2> B;
  B << 1, 0, 0, 0, 0.5, 2;
  const Eigen::Vector3d x0(1, -1, 0.5);
  const Eigen::Vector2d u(0.7, -1.3);
  const Eigen::Matrix3d eAt = (A * 2.0).exp();
  const Eigen::Vector3d exact = eAt * x0 + A.inverse() * (eAt - Eigen::Matrix3d::Identity()) * B * u;
  EXPECT_NEAR(sim.signal("ss.a_ft").data[0], exact(0), 1e-8);
  EXPECT_NEAR(sim.signal("ss.b_ft").data[0], exact(1), 1e-8);
  EXPECT_NEAR(sim.signal("ss.c_ft").data[0], exact(2), 1e-8);
  EXPECT_EQ(sim.signal("ss.a_ft").unit, "ft");
}

TEST(LinearStateSpace, FrequencyResponseAtResonance) {
  // G(jw) = wn^2 / (wn^2 - w^2 + 2 j zeta wn w); at w = wn: |G| = 1/(2 zeta) = 5, phase -90 deg.
  const double w = 2.0;
  DiagramBuilder b;
  b.add(make("state_space", "ss", kOscillator));
  b.add(std::make_unique<TestSignal>("sine", [w](double t) { return std::sin(w * t); }));
  b.connect("ss", "u", "sine.y");
  Simulation sim(b.build(0.005), SolverKind::rk4);
  sim.initialize();
  ASSERT_TRUE(sim.run_until(80.0));  // transient e^{-0.2 t}: 1e-7 left
  const std::complex<double> G = 4.0 / std::complex<double>(4.0 - w * w, 2 * 0.1 * 2.0 * w);
  EXPECT_NEAR(std::abs(G), 5.0, 1e-12);
  double worst = 0;
  for (int k = 0; k < 700; ++k) {  // more than one period
    ASSERT_TRUE(sim.step());
    const double expected = std::abs(G) * std::sin(w * sim.time_s() + std::arg(G));
    worst = std::max(worst, std::abs(sim.signal("ss.y").data[0] - expected));
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(LinearStateSpace, FeedthroughFollowsColumnsAndRowsOfD) {
  const char* toml =
      "A = [[-1]]\n"
      "B = [[1, 1]]\n"
      "C = [[1], [2]]\n"
      "D = [[0, 0], [0, 3]]\n"
      "input_names = [\"u1\", \"u2\"]\n"
      "output_names = [\"y1\", \"y2\"]\n";
  auto blk = make("state_space", "ss", toml);
  EXPECT_FALSE(blk->inputs()[static_cast<size_t>(blk->input_index("u1"))].feedthrough);
  EXPECT_TRUE(blk->inputs()[static_cast<size_t>(blk->input_index("u2"))].feedthrough);
  EXPECT_FALSE(blk->outputs()[static_cast<size_t>(blk->output_index("y1"))].direct);
  EXPECT_TRUE(blk->outputs()[static_cast<size_t>(blk->output_index("y2"))].direct);

  // y2 = 2 x + 3 u2 right after start (x = 0): the direct term is applied.
  DiagramBuilder b;
  b.add(std::move(blk));
  b.add(std::make_unique<TestSignal>("c", [](double) { return 2.0; }));
  b.connect("ss", "u2", "c.y");
  Simulation sim(b.build(0.01), SolverKind::rk4);
  sim.initialize();
  EXPECT_DOUBLE_EQ(sim.signal("ss.y2").data[0], 6.0);
  EXPECT_DOUBLE_EQ(sim.signal("ss.y1").data[0], 0.0);
}

TEST(LinearStateSpace, LoopAroundStrictlyProperModelIsNotAlgebraic) {
  // Unity negative feedback around 1/(s+1) through a direct gain: closed loop
  // pole at -1 - k; step response of the reference-free loop with x0 = 1:
  // x(t) = e^{-(1+k) t}.
  DiagramBuilder b;
  b.add(make("state_space", "ss", "A = [[-1]]\nB = [[1]]\nx0 = [1]\n"));
  b.add(std::make_unique<TestGain>("k", -2.0));
  b.connect("k", "u", "ss.y");
  b.connect("ss", "u", "k.y");
  Simulation sim(b.build(0.001), SolverKind::rk4);
  sim.initialize();
  ASSERT_TRUE(sim.run_until(1.0));
  EXPECT_NEAR(sim.signal("ss.y").data[0], std::exp(-3.0), 1e-9);

  // The same loop around a model with D != 0 is algebraic, and is rejected.
  DiagramBuilder b2;
  b2.add(make("state_space", "ss", "A = [[-1]]\nB = [[1]]\nD = [[0.5]]\n"));
  b2.add(std::make_unique<TestGain>("k", -2.0));
  b2.connect("k", "u", "ss.y");
  b2.connect("ss", "u", "k.y");
  EXPECT_THROW(b2.build(0.01), InputError);
}

constexpr const char* kDiscrete =
    "A = [[0.5, 0.2], [-0.1, 0.9]]\n"
    "B = [[1], [0.5]]\n"
    "C = [[1, -1]]\n"
    "D = [[0.25]]\n"
    "x0 = [1, 2]\n";

// x[k+1] = A x[k] + B u with u = 2, y = C x + D u, computed here independently.
std::vector<double> discrete_outputs(int count) {
  Eigen::Matrix2d A;
  A << 0.5, 0.2, -0.1, 0.9;
  const Eigen::Vector2d B(1, 0.5);
  Eigen::Vector2d x(1, 2);
  std::vector<double> y;
  for (int k = 0; k < count; ++k) {
    y.push_back(x(0) - x(1) + 0.25 * 2.0);
    x = A * x + B * 2.0;
  }
  return y;
}

TEST(LinearStateSpace, DiscreteFollowsItsRecurrenceEveryStep) {
  // Sampled at the base step: y at step n is y[n].
  auto blk = make("discrete_state_space", "dss", std::string(kDiscrete) + "sample_s = 0.01\n");
  EXPECT_EQ(blk->update_every(), 1);
  EXPECT_EQ(blk->num_discrete_states(), 2);
  EXPECT_EQ(blk->num_continuous_states(), 0);
  DiagramBuilder b;
  b.add(std::move(blk));
  b.add(std::make_unique<TestSignal>("u", [](double) { return 2.0; }));
  b.connect("dss", "u", "u.y");
  Simulation sim(b.build(0.01), SolverKind::euler);
  sim.initialize();
  const std::vector<double> expected = discrete_outputs(30);
  for (size_t n = 0; n < expected.size(); ++n) {
    EXPECT_NEAR(sim.signal("dss.y").data[0], expected[n], 1e-12) << "step " << n;
    ASSERT_TRUE(sim.step());
  }
}

TEST(LinearStateSpace, DiscreteAtAMultipleOfTheStepHoldsEachSample) {
  // sample_s = 0.05 on a 0.01 s base step: one update per 5 base steps, and
  // the output walks through the same recurrence, each value held 5 steps.
  auto blk = make("discrete_state_space", "dss", std::string(kDiscrete) + "sample_s = 0.05\n");
  EXPECT_EQ(blk->update_every(), 5);
  DiagramBuilder b;
  b.add(std::move(blk));
  b.add(std::make_unique<TestSignal>("u", [](double) { return 2.0; }));
  b.connect("dss", "u", "u.y");
  Simulation sim(b.build(0.01), SolverKind::euler);
  sim.initialize();
  std::vector<double> held{sim.signal("dss.y").data[0]};
  std::vector<int> run{1};
  for (int n = 0; n < 51; ++n) {
    ASSERT_TRUE(sim.step());
    const double y = sim.signal("dss.y").data[0];
    if (y == held.back()) {
      ++run.back();
    } else {
      held.push_back(y);
      run.push_back(1);
    }
  }
  const std::vector<double> expected = discrete_outputs(static_cast<int>(held.size()));
  ASSERT_GE(held.size(), 10u);
  for (size_t k = 0; k < held.size(); ++k) EXPECT_NEAR(held[k], expected[k], 1e-12) << "sample " << k;
  for (size_t k = 1; k + 1 < run.size(); ++k) EXPECT_EQ(run[k], 5) << "sample " << k;
}

TEST(LinearStateSpace, DefaultsAndNames) {
  auto blk = make("state_space", "ss",
                  "A = [[0, 1], [0, 0]]\nB = [[0], [1]]\nstate_names = [\"h_ft\", \"hdot_fps\"]\n"
                  "note = \"n\"\nsource = \"s\"\n");
  const auto& ss = dynamic_cast<const StateSpace&>(*blk);
  EXPECT_TRUE(ss.model().C.isIdentity());
  EXPECT_TRUE(ss.model().D.isZero());
  EXPECT_EQ(ss.model().note, "n");
  EXPECT_EQ(blk->continuous_states()[1].name, "hdot_fps");
  EXPECT_EQ(blk->continuous_states()[1].unit, "ft/s");
  EXPECT_EQ(blk->outputs().size(), 1u);
  EXPECT_EQ(blk->outputs()[0].size, 2);
  EXPECT_EQ(unit_from_name("q_radps"), "rad/s");
  EXPECT_EQ(unit_from_name("tau_s"), "s");
  EXPECT_EQ(unit_from_name("nz_g"), "g");
  EXPECT_EQ(unit_from_name("collective"), "");
}

// ---- bad input: each check names the file, line, key, expectation, finding ----

TEST(LinearStateSpaceInput, ANotSquare) {
  const std::string e = error_of("state_space", "A = [[1, 2, 3], [4, 5, 6]]\nB = [[1], [1]]\n");
  EXPECT_NE(e.find("test.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("'A'"), std::string::npos) << e;
  EXPECT_NE(e.find("square"), std::string::npos) << e;
  EXPECT_NE(e.find("2 x 3"), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, BRowsMustMatchA) {
  const std::string e = error_of("state_space", "A = [[1, 0], [0, 1]]\nB = [[1], [1], [1]]\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'B'"), std::string::npos) << e;
  EXPECT_NE(e.find("2 rows"), std::string::npos) << e;
  EXPECT_NE(e.find("3 x 1"), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, FlatBIsOneRowNotAColumn) {
  const std::string e = error_of("state_space", "A = [[1, 0], [0, 1]]\nB = [1, 1]\n");
  EXPECT_NE(e.find("'B'"), std::string::npos) << e;
  EXPECT_NE(e.find("1 x 2"), std::string::npos) << e;
  EXPECT_NE(e.find("[[b1], [b2]"), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, CColumnsMustMatchA) {
  const std::string e = error_of("state_space", "A = [[1, 0], [0, 1]]\nB = [[1], [1]]\nC = [[1, 0, 0]]\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'C'"), std::string::npos) << e;
  EXPECT_NE(e.find("1 x 3"), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, DMustBeRowsOfCByColumnsOfB) {
  const std::string e =
      error_of("state_space", "A = [[1, 0], [0, 1]]\nB = [[1], [1]]\nC = [[1, 0]]\nD = [[0, 0]]\n");
  EXPECT_NE(e.find("test.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("'D'"), std::string::npos) << e;
  EXPECT_NE(e.find("1 x 1"), std::string::npos) << e;
  EXPECT_NE(e.find("1 x 2"), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, NameCountsAndDuplicates) {
  std::string e = error_of("state_space", "A = [[1]]\nB = [[1]]\ninput_names = [\"a\", \"b\"]\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'input_names'"), std::string::npos) << e;
  EXPECT_NE(e.find("1 names"), std::string::npos) << e;
  EXPECT_NE(e.find("2 names"), std::string::npos) << e;

  e = error_of("state_space", "A = [[1, 0], [0, 1]]\nB = [[1], [1]]\nstate_names = [\"a\", \"a\"]\n");
  EXPECT_NE(e.find("'state_names'"), std::string::npos) << e;
  EXPECT_NE(e.find("\"a\" twice"), std::string::npos) << e;

  e = error_of("state_space", "A = [[1]]\nB = [[1]]\noutput_names = [\"q rad\"]\n");
  EXPECT_NE(e.find("'output_names'"), std::string::npos) << e;
  EXPECT_NE(e.find("\"q rad\""), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, InitialStateLength) {
  const std::string e = error_of("state_space", "A = [[1]]\nB = [[1]]\nx0 = [1, 2]\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'x0'"), std::string::npos) << e;
  EXPECT_NE(e.find("1 numbers"), std::string::npos) << e;
  EXPECT_NE(e.find("2 numbers"), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, NonFiniteEntry) {
  const std::string e = error_of("state_space", "A = [[nan]]\nB = [[1]]\n");
  EXPECT_NE(e.find("test.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
}

TEST(LinearStateSpaceInput, SamplePeriodMustBeAMultipleOfTheStep) {
  const std::string e = error_of("discrete_state_space", "A = [[0.5]]\nB = [[1]]\nsample_s = 0.015\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'sample_s'"), std::string::npos) << e;
  EXPECT_NE(e.find("multiple"), std::string::npos) << e;
  EXPECT_NE(e.find("dt = 0.01 s"), std::string::npos) << e;
  EXPECT_NE(e.find("found 0.01"), std::string::npos) << e;  // 0.015 as TOML prints it
}

}  // namespace
}  // namespace pheagle
