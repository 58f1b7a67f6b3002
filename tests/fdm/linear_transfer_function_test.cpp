// The transfer_function block: its realization against polynomial evaluation,
// step responses against analytic formulas (Cessna 172, first order), the
// thesis's integrator test systems, agreement with the state-space form of the
// same system, and the input checks.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <functional>

#include <Eigen/Dense>

#include "app/all_blocks.h"
#include "fdm/transfer_function.h"
#include "sim/config.h"
#include "sim/diagram.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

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

std::unique_ptr<Block> make(const std::string& type, const std::string& name,
                            const std::string& toml) {
  const Config cfg = Config::parse(toml, "test.toml");
  const BlockType* t = all_blocks().find(type);
  EXPECT_NE(t, nullptr) << type;
  auto b = t->make(name, cfg, LoadContext{});
  cfg.check_all_used();
  return b;
}

std::string error_of(const std::string& toml) {
  try {
    make("transfer_function", "tf", toml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A step of `amplitude` into the block's input `in`, stepping `sim` by `dt`;
// returns the simulation (the block is "tf").
std::unique_ptr<Simulation> step_sim(std::unique_ptr<Block> blk, const std::string& in, double amplitude,
                                     double dt, SolverKind solver) {
  DiagramBuilder b;
  b.add(std::move(blk));
  b.add(std::make_unique<TestSignal>("step", [amplitude](double) { return amplitude; }));
  b.connect("tf", in, "step.y");
  auto sim = std::make_unique<Simulation>(b.build(dt), solver);
  sim->initialize();
  return sim;
}

std::complex<double> polyval(const std::vector<double>& c, std::complex<double> s) {
  std::complex<double> v = 0;
  for (double k : c) v = v * s + k;
  return v;
}

// Unit step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), zeta < 1.
double second_order_step(double wn, double zeta, double t) {
  const double wd = wn * std::sqrt(1 - zeta * zeta);
  return 1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t));
}

TEST(LinearTransferFunction, RealizationReproducesTheRationalFunction) {
  // Proper, with a leading denominator coefficient to normalize away.
  const TransferFunction tf{{2, 3, 1}, {4, 2, 8}};
  const LinearModel m = realize(tf);
  ASSERT_EQ(m.num_states(), 2);
  for (std::complex<double> s : {std::complex<double>(0, 0), {0, 1.5}, {-0.3, 2}, {5, -1}}) {
    const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(2, 2);
    const std::complex<double> g =
        (m.C.cast<std::complex<double>>() * (s * I - m.A.cast<std::complex<double>>()).inverse() *
         m.B.cast<std::complex<double>>())(0, 0) +
        m.D(0, 0);
    const std::complex<double> exact = polyval(tf.num, s) / polyval(tf.den, s);
    EXPECT_NEAR(std::abs(g - exact), 0.0, 1e-12) << s;
  }
  EXPECT_DOUBLE_EQ(m.D(0, 0), 0.5);  // b0 / a0
  // Poles: eigenvalues of A are the roots of the denominator.
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(m.A).eigenvalues();
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(std::abs(polyval(tf.den, ev(i))), 0.0, 1e-12);
}

TEST(LinearTransferFunction, ThirdOrderStrictlyProperRealization) {
  const TransferFunction tf{{0, 0, 5, 1}, {1, 6, 11, 6}};  // leading zeros of num ignored
  const LinearModel m = realize(tf);
  ASSERT_EQ(m.num_states(), 3);
  EXPECT_EQ(m.D(0, 0), 0.0);
  const std::complex<double> s(0.2, 1.1);
  const Eigen::MatrixXcd I = Eigen::MatrixXcd::Identity(3, 3);
  const std::complex<double> g = (m.C.cast<std::complex<double>>() *
                                  (s * I - m.A.cast<std::complex<double>>()).inverse() *
                                  m.B.cast<std::complex<double>>())(0, 0);
  EXPECT_NEAR(std::abs(g - (5.0 * s + 1.0) / ((s + 1.0) * (s + 2.0) * (s + 3.0))), 0.0, 1e-12);
}

TEST(LinearTransferFunction, Cessna172StepMatchesSecondOrderFormula) {
  auto sim = step_sim(make("transfer_function", "tf", "num = [36.3271]\nden = [1, 8.2998, 36.3271]\n"),
                      "u", 1.0, 0.01, SolverKind::rk4);
  const double wn = std::sqrt(36.3271), zeta = 8.2998 / (2 * wn);
  EXPECT_NEAR(wn, 6.0272, 1e-4);  // the thesis's figures
  EXPECT_NEAR(zeta, 0.68852, 1e-5);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(sim->step());
    worst = std::max(worst, std::abs(sim->signal("tf.y").data[0] - second_order_step(wn, zeta, sim->time_s())));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(LinearTransferFunction, FirstOrderGainTau) {
  auto sim = step_sim(make("transfer_function", "tf", "gain = 3\ntau = \"200 ms\"\n"), "u", 1.0, 0.001,
                      SolverKind::rk4);
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(sim->step());
    const double t = sim->time_s();
    ASSERT_NEAR(sim->signal("tf.y").data[0], 3 * (1 - std::exp(-t / 0.2)), 1e-9) << t;
  }
}

TEST(LinearTransferFunction, ThesisEulerTest10OverSPlus10) {
  // The thesis: 10/(s+10), 25 deg step, Euler, dt 0.01, 1 s, compared with
  // Simulink's Euler. Euler's own recurrence is y_n = 25 (1 - (1 - 10 dt)^n)
  // (exactly what any correct Euler gives); against the analytic
  // 25 (1 - e^{-10 t}) it is off by up to 1.9 % of the final value at a dt
  // that is a tenth of the time constant, and converges by t = 1 s.
  auto sim = step_sim(make("transfer_function", "tf", "num = [10]\nden = [1, 10]\n"), "u", 25.0, 0.01,
                      SolverKind::euler);
  for (int n = 1; n <= 100; ++n) {
    ASSERT_TRUE(sim->step());
    const double y = sim->signal("tf.y").data[0];
    EXPECT_NEAR(y, 25 * (1 - std::pow(0.9, n)), 1e-10);
    EXPECT_NEAR(y, 25 * (1 - std::exp(-10 * sim->time_s())), 0.02 * 25);
  }
  EXPECT_NEAR(sim->signal("tf.y").data[0], 25 * (1 - std::exp(-10.0)), 0.001 * 25);
}

TEST(LinearTransferFunction, ThesisRk4SecondOrderTests) {
  // K wn^2 / (s^2 + 2 zeta wn s + wn^2), wn 0.12845, zeta 0.5 and 0.724, unit
  // step, RK4, dt 0.5, 100 s: within 0.5 % of the analytic response.
  for (double zeta : {0.5, 0.724}) {
    const double K = 10, wn = 0.12845;
    const std::string toml = "gain = 10\nzeta = " + std::to_string(zeta) + "\nwn = 0.12845\n";
    auto sim = step_sim(make("transfer_function", "tf", toml), "u", 1.0, 0.5, SolverKind::rk4);
    for (int n = 1; n <= 200; ++n) {
      ASSERT_TRUE(sim->step());
      EXPECT_NEAR(sim->signal("tf.y").data[0], K * second_order_step(wn, zeta, sim->time_s()), 0.005 * K)
          << "zeta " << zeta << " t " << sim->time_s();
    }
    EXPECT_NEAR(sim->time_s(), 100.0, 1e-12);
  }
}

TEST(LinearTransferFunction, AgreesWithThePhysicalStateSpaceForm) {
  // Navion pitch literal factor: q/de = K wn^2/(s^2 + 2 zeta wn s + wn^2) as a
  // transfer function, and as the state space x = [q, q'] written by hand.
  const double K = -1.7323, zeta = 0.9725, wn = 2.55;
  DiagramBuilder b;
  b.add(make("transfer_function", "tf",
             "gain = -1.7323\nzeta = 0.9725\nwn = \"2.55 rad/s\"\n"
             "input_names = [\"elevator_rad\"]\noutput_names = [\"q_radps\"]\n"));
  b.add(make("state_space", "ss",
             "A = [[0, 1], [" + std::to_string(-wn * wn) + ", " + std::to_string(-2 * zeta * wn) + "]]\n" +
                 "B = [[0], [" + std::to_string(K * wn * wn) + "]]\nC = [[1, 0]]\n"));
  b.add(std::make_unique<TestSignal>("de", [](double t) { return t < 1.0 ? 0.02 : -0.01; }));
  b.connect("tf", "elevator_rad", "de.y");
  b.connect("ss", "u", "de.y");
  Simulation sim(b.build(0.01), SolverKind::rk4);
  sim.initialize();
  EXPECT_EQ(sim.signal("tf.q_radps").unit, "rad/s");
  double worst = 0, biggest = 0;
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(sim.step());
    const double a = sim.signal("tf.q_radps").data[0], s = sim.signal("ss.y").data[0];
    worst = std::max(worst, std::abs(a - s));
    biggest = std::max(biggest, std::abs(s));
  }
  EXPECT_GT(biggest, 0.02);  // the response is not trivially zero
  EXPECT_LT(worst, 1e-6);    // std::to_string rounds the hand matrices to 1e-6
}

TEST(LinearTransferFunction, NumDenAndZetaWnFormsAgree) {
  // The C172 coefficients and their printed wn / zeta describe the same system.
  auto a = step_sim(make("transfer_function", "tf", "num = [36.3271]\nden = [1, 8.2998, 36.3271]\n"), "u", 1,
                    0.01, SolverKind::rk4);
  auto b = step_sim(make("transfer_function", "tf", "zeta = 0.68852\nwn = 6.0272\n"), "u", 1, 0.01,
                    SolverKind::rk4);
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(a->step());
    ASSERT_TRUE(b->step());
    EXPECT_NEAR(a->signal("tf.y").data[0], b->signal("tf.y").data[0], 1e-4);
  }
}

TEST(LinearTransferFunction, ProperTransferFunctionHasDirectFeedthrough) {
  // (s + 2)/(s + 1): y(0+) = 1 (the D term), y(t) = 2 - e^{-t} for a unit step.
  auto blk = make("transfer_function", "tf", "num = [1, 2]\nden = [1, 1]\n");
  EXPECT_TRUE(blk->outputs()[0].direct);
  EXPECT_TRUE(blk->inputs()[0].feedthrough);
  auto sim = step_sim(std::move(blk), "u", 1.0, 0.01, SolverKind::rk4);
  EXPECT_NEAR(sim->signal("tf.y").data[0], 1.0, 1e-12);
  ASSERT_TRUE(sim->run_until(2.0));
  EXPECT_NEAR(sim->signal("tf.y").data[0], 2 - std::exp(-2.0), 1e-8);

  auto strict = make("transfer_function", "tf", "num = [1]\nden = [1, 1]\n");
  EXPECT_FALSE(strict->outputs()[0].direct);
  EXPECT_FALSE(strict->inputs()[0].feedthrough);
}

// ---- bad input ----

TEST(LinearTransferFunctionInput, Improper) {
  const std::string e = error_of("num = [1, 0, 0]\nden = [1, 1]\n");
  EXPECT_NE(e.find("test.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("'num'"), std::string::npos) << e;
  EXPECT_NE(e.find("proper"), std::string::npos) << e;
  EXPECT_NE(e.find("[1, 0, 0]"), std::string::npos) << e;
}

TEST(LinearTransferFunctionInput, ZeroLeadingDenominator) {
  const std::string e = error_of("num = [1]\nden = [0, 1, 1]\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'den'"), std::string::npos) << e;
  EXPECT_NE(e.find("nonzero leading"), std::string::npos) << e;
  EXPECT_NE(e.find("[0, 1, 1]"), std::string::npos) << e;
}

TEST(LinearTransferFunctionInput, DenominatorOfOrderZero) {
  const std::string e = error_of("num = [1]\nden = [2]\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("order 1"), std::string::npos) << e;
  EXPECT_NE(e.find("[2]"), std::string::npos) << e;
}

TEST(LinearTransferFunctionInput, ExactlyOneForm) {
  std::string e = error_of("num = [1]\nden = [1, 1]\nzeta = 0.5\nwn = 2\n");
  EXPECT_NE(e.find("one of: num + den; gain + zeta + wn; gain + tau"), std::string::npos) << e;
  EXPECT_NE(e.find("more than one form"), std::string::npos) << e;
  e = error_of("gain = 2\n");
  EXPECT_NE(e.find("none of these keys"), std::string::npos) << e;
  e = error_of("num = [1]\nden = [1, 1]\ngain = 2\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'gain'"), std::string::npos) << e;
}

TEST(LinearTransferFunctionInput, NaturalFrequencyAndTimeConstantPositive) {
  std::string e = error_of("zeta = 0.5\nwn = -1\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'wn'"), std::string::npos) << e;
  EXPECT_NE(e.find("positive"), std::string::npos) << e;
  EXPECT_NE(e.find("-1"), std::string::npos) << e;
  e = error_of("tau = \"0 s\"\n");
  EXPECT_NE(e.find("test.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("'tau'"), std::string::npos) << e;
  EXPECT_NE(e.find("\"0 s\""), std::string::npos) << e;
}

TEST(LinearTransferFunctionInput, MoreThanOneInputName) {
  const std::string e = error_of("num = [1]\nden = [1, 1]\ninput_names = [\"a\", \"b\"]\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'input_names'"), std::string::npos) << e;
  EXPECT_NE(e.find("1 names"), std::string::npos) << e;
}

}  // namespace
}  // namespace pheagle
