// The kinematics ("Euler") block against closed-form motions: constant pitch
// rate (theta = q t, and a loop through the vertical), a constant yaw rate (a
// circle of radius V/r), a steady climb (vdown = -V sin(theta - alpha)), and
// its Euler/quaternion conversions.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "app/all_blocks.h"
#include "fdm/kinematics.h"
#include "sim/config.h"
#include "sim/diagram.h"
#include "sim/simulation.h"
#include "sim/units.h"

namespace pheagle {
namespace {

constexpr double kPi = std::numbers::pi;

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

std::unique_ptr<Block> make(const std::string& toml) {
  const Config cfg = Config::parse(toml, "test.toml");
  auto b = all_blocks().find("kinematics")->make("kin", cfg, LoadContext{});
  cfg.check_all_used();
  return b;
}

struct Inputs {
  double p = 0, q = 0, r = 0, vt = 0, alpha = 0, beta = 0;
};

std::unique_ptr<Simulation> fly(const std::string& toml, const Inputs& in, double dt) {
  DiagramBuilder b;
  b.add(make(toml));
  const std::pair<const char*, double> wires[] = {{"p_radps", in.p},   {"q_radps", in.q},
                                                  {"r_radps", in.r},   {"vt_fps", in.vt},
                                                  {"alpha_rad", in.alpha}, {"beta_rad", in.beta}};
  for (const auto& [port, value] : wires) {
    const std::string src = std::string("c_") + port;
    const double v = value;
    b.add(std::make_unique<TestSignal>(src, [v](double) { return v; }));
    b.connect("kin", port, src + ".y");
  }
  auto sim = std::make_unique<Simulation>(b.build(dt), SolverKind::rk4);
  sim->initialize();
  return sim;
}

double sig(const Simulation& sim, const char* port) {
  return sim.signal(std::string("kin.") + port).data[0];
}

TEST(LinearKinematics, ConstantPitchRateGivesThetaEqualsQt) {
  auto sim = fly("alt_ft = 1000\n", Inputs{0, 0.1, 0, 200, 0, 0}, 0.01);
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(sim->step());
    const double t = sim->time_s();
    ASSERT_NEAR(sig(*sim, "theta_rad"), 0.1 * t, 1e-9) << t;
    ASSERT_NEAR(sig(*sim, "phi_rad"), 0.0, 1e-12);
    ASSERT_NEAR(sig(*sim, "psi_rad"), 0.0, 1e-12);
  }
  // Position: a pull-up arc of radius V/q = 2000 ft from level flight.
  const double t = sim->time_s(), R = 2000;
  EXPECT_NEAR(sig(*sim, "north_ft"), R * std::sin(0.1 * t), 1e-5);
  EXPECT_NEAR(sig(*sim, "alt_ft"), 1000 + R * (1 - std::cos(0.1 * t)), 1e-5);
}

TEST(LinearKinematics, LoopsThroughTheVerticalWithoutBreaking) {
  // q = 0.5 rad/s for a whole loop (4 pi s): the quaternion is a rotation
  // about body y by q t, the path a circle of radius V/q in the north-down plane.
  const double q = 0.5, V = 150, R = V / q;
  auto sim = fly("", Inputs{0, q, 0, V, 0, 0}, 0.005);
  bool passed_vertical = false;
  for (int k = 0; k < 2513; ++k) {  // 12.565 s: just short of a full loop
    ASSERT_TRUE(sim->step());
    const double t = sim->time_s(), a = q * t;
    const SignalRef quat = sim->signal("kin.quat");
    // q(t) = [cos(a/2), 0, sin(a/2), 0] up to sign.
    const double sign = quat.data[0] * std::cos(a / 2) + quat.data[2] * std::sin(a / 2) >= 0 ? 1 : -1;
    ASSERT_NEAR(sign * quat.data[0], std::cos(a / 2), 1e-9) << t;
    ASSERT_NEAR(sign * quat.data[2], std::sin(a / 2), 1e-9) << t;
    ASSERT_NEAR(quat.data[1], 0.0, 1e-12);
    ASSERT_NEAR(sig(*sim, "north_ft"), R * std::sin(a), 1e-5) << t;
    ASSERT_NEAR(sig(*sim, "alt_ft"), R * (1 - std::cos(a)), 1e-5) << t;
    // Pitch attitude as 3-2-1 Euler angles: theta = asin(sin a), finite everywhere.
    ASSERT_TRUE(std::isfinite(sig(*sim, "theta_rad")) && std::isfinite(sig(*sim, "phi_rad")));
    // (Near the vertical asin amplifies the quaternion's 1e-9 into ~1e-5.)
    ASSERT_NEAR(sig(*sim, "theta_rad"), std::asin(std::sin(a)), 1e-4) << t;
    if (a > kPi / 2 + 0.1 && a < kPi) {
      passed_vertical = true;
      // Over the top and inverted: bank and heading flip to 180 deg.
      EXPECT_NEAR(std::abs(sig(*sim, "phi_rad")), kPi, 1e-6);
      EXPECT_NEAR(std::abs(sig(*sim, "psi_rad")), kPi, 1e-6);
      EXPECT_LT(sig(*sim, "vnorth_fps"), 0.0);  // flying back south
    }
  }
  EXPECT_TRUE(passed_vertical);
}

TEST(LinearKinematics, ConstantYawRateFliesACircleOfRadiusVOverR) {
  const double r = 0.2, V = 176, R = V / r;
  auto sim = fly("alt_ft = 500\nnorth_ft = 100\neast_ft = -50\n", Inputs{0, 0, r, V, 0, 0}, 0.01);
  for (int k = 0; k < 3000; ++k) {
    ASSERT_TRUE(sim->step());
    const double t = sim->time_s();
    ASSERT_NEAR(sig(*sim, "north_ft"), 100 + R * std::sin(r * t), 1e-5) << t;
    ASSERT_NEAR(sig(*sim, "east_ft"), -50 + R * (1 - std::cos(r * t)), 1e-5) << t;
    ASSERT_NEAR(sig(*sim, "alt_ft"), 500, 1e-9);
    const double dn = sig(*sim, "north_ft") - 100, de = sig(*sim, "east_ft") - (-50 + R);
    ASSERT_NEAR(std::hypot(dn, de), R, 1e-5);
    ASSERT_NEAR(std::remainder(sig(*sim, "psi_rad") - r * t, 2 * kPi), 0.0, 1e-9);
  }
}

TEST(LinearKinematics, ClimbRateFromThetaAndAlpha) {
  // theta 10 deg, alpha 4 deg: flight path 6 deg, vdown = -V sin 6 deg.
  const double V = 175.215;
  auto sim = fly("theta = \"10 deg\"\nalt_ft = 2000\n", Inputs{0, 0, 0, V, 4 * kRadPerDeg, 0}, 0.01);
  EXPECT_NEAR(sig(*sim, "theta_rad"), 10 * kRadPerDeg, 1e-12);
  EXPECT_NEAR(sig(*sim, "vdown_fps"), -V * std::sin(6 * kRadPerDeg), 1e-9);
  EXPECT_NEAR(sig(*sim, "vnorth_fps"), V * std::cos(6 * kRadPerDeg), 1e-9);
  ASSERT_TRUE(sim->run_until(10.0));
  EXPECT_NEAR(sig(*sim, "alt_ft"), 2000 + 10 * V * std::sin(6 * kRadPerDeg), 1e-6);
  EXPECT_NEAR(sig(*sim, "north_ft"), 10 * V * std::cos(6 * kRadPerDeg), 1e-6);
}

TEST(LinearKinematics, SideslipPointsTheVelocityOffTheNose) {
  // Heading 90 deg (east), beta 5 deg: the velocity is 5 deg right of the nose.
  const double V = 100;
  auto sim = fly("psi = \"90 deg\"\n", Inputs{0, 0, 0, V, 0, 5 * kRadPerDeg}, 0.01);
  EXPECT_NEAR(sig(*sim, "veast_fps"), V * std::cos(5 * kRadPerDeg), 1e-9);
  EXPECT_NEAR(sig(*sim, "vnorth_fps"), -V * std::sin(5 * kRadPerDeg), 1e-9);
  EXPECT_NEAR(sig(*sim, "vt_fps"), V, 1e-9);  // the speed the HUD shows: the airspeed in
}

TEST(LinearKinematics, EulerQuaternionRoundTrip) {
  for (double phi : {-2.5, -0.3, 0.0, 1.2})
    for (double theta : {-1.4, -0.2, 0.0, 0.7, 1.5})
      for (double psi : {-3.0, -1.0, 0.5, 2.9}) {
        const Eigen::Vector3d e =
            kinematics::euler_from_quat(kinematics::quat_from_euler(phi, theta, psi));
        EXPECT_NEAR(e.x(), phi, 1e-12);
        EXPECT_NEAR(e.y(), theta, 1e-12);
        EXPECT_NEAR(e.z(), psi, 1e-12);
      }
  // Independent check of the convention: a nose-up body x axis points up (-D).
  const Eigen::Vector3d nose = kinematics::quat_from_euler(0, 0.3, 0) * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(nose.z(), -std::sin(0.3), 1e-15);
  // A right bank puts the body y axis (right wing) down.
  const Eigen::Vector3d wing = kinematics::quat_from_euler(0.4, 0, 0) * Eigen::Vector3d::UnitY();
  EXPECT_NEAR(wing.z(), std::sin(0.4), 1e-15);
}

TEST(LinearKinematics, QuaternionStaysUnitUnderTumbling) {
  auto sim = fly("", Inputs{1.0, -0.7, 0.4, 100, 0.1, -0.05}, 0.02);
  ASSERT_TRUE(sim->run_until(60.0));
  const SignalRef q = sim->signal("kin.quat");
  const double n = std::sqrt(q.data[0] * q.data[0] + q.data[1] * q.data[1] + q.data[2] * q.data[2] +
                             q.data[3] * q.data[3]);
  EXPECT_NEAR(n, 1.0, 1e-12);
  // The state itself is projected back onto |q| = 1 after each step.
  const auto x = sim->x();
  EXPECT_NEAR(std::sqrt(x[3] * x[3] + x[4] * x[4] + x[5] * x[5] + x[6] * x[6]), 1.0, 1e-12);
  // Speed is conserved by any rotation: |v_ned| = V.
  EXPECT_NEAR(std::hypot(sig(*sim, "vnorth_fps"), sig(*sim, "veast_fps"), sig(*sim, "vdown_fps")), 100.0, 1e-9);
}

TEST(LinearKinematics, PositionAndAttitudeAreStateOutputs) {
  auto blk = make("");
  for (const char* port : {"north_ft", "east_ft", "alt_ft", "phi_rad", "theta_rad", "psi_rad", "quat"})
    EXPECT_FALSE(blk->outputs()[static_cast<size_t>(blk->output_index(port))].direct) << port;
  for (const char* port : {"p_radps", "q_radps", "r_radps"})
    EXPECT_FALSE(blk->inputs()[static_cast<size_t>(blk->input_index(port))].feedthrough) << port;
}

TEST(LinearKinematicsInput, AngleInAnIncompatibleUnit) {
  try {
    make("theta = \"3 ft\"\n");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.toml:1"), std::string::npos) << m;
    EXPECT_NE(m.find("'theta'"), std::string::npos) << m;
    EXPECT_NE(m.find("\"3 ft\""), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace pheagle
