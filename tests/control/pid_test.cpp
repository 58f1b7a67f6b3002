#include <gtest/gtest.h>

#include <cmath>

#include "control_test_util.h"

namespace pheagle::test {
namespace {

// Unity feedback around the plant 1/(s + 1) (a low_pass with tau = 1):
//   r -> sum(+r, -y) -> pid -> plant -> y
void closed_loop(Rig& rig, const std::string& pid_params) {
  rig.add("sum", "err", "signs = \"+-\"\n");
  rig.add("pid", "pid", pid_params);
  rig.add("low_pass", "plant", "tau_s = 1.0\n");
  rig.connect("err", "u1", "ref.y");
  rig.connect("err", "u2", "plant.y");
  rig.connect("pid", "u", "err.y");
  rig.connect("plant", "u", "pid.y");
}

// PI with kp = ki = 2: T(s) = (2s + 2)/(s^2 + 3s + 2) = 2/(s + 2), so a unit
// step gives y = 1 - exp(-2t) and the command u = 2 e + 2 int e.
TEST(Pid, PiClosedLoopMatchesTheAnalyticResponse) {
  Rig rig;
  rig.add("constant", "ref", "value = 1.0\n");
  closed_loop(rig, "kp = 2.0\nki = 2.0\n");
  Simulation& sim = rig.build();
  for (int k = 0; k <= 500; ++k) {
    const double t = sim.time_s();
    ASSERT_NEAR(rig.y("plant.y"), 1.0 - std::exp(-2.0 * t), 1e-9) << "t = " << t;
    // u = y' + y = 2 e^{-2t} + 1 - e^{-2t} = 1 + e^{-2t}
    ASSERT_NEAR(rig.y("pid.y"), 1.0 + std::exp(-2.0 * t), 1e-9) << "t = " << t;
    sim.step();
  }
}

// The filtered derivative kd s / (tau s + 1) of a unit step: (kd/tau) exp(-t/tau).
TEST(Pid, FilteredDerivativeOfAStep) {
  Rig rig;
  rig.add("constant", "one", "value = 1.0\n");
  rig.add("pid", "d", "kp = 0.0\nkd = 0.3\ntau_d_s = 0.1\n");
  rig.connect("d", "u", "one.y");
  Simulation& sim = rig.build();
  for (int k = 0; k <= 100; ++k) {
    const double t = sim.time_s();
    // RK4's global error on the filter mode A e^{-t/tau}: at most A z^4 / (120 e),
    // z = dt/tau = 0.1; bounded here by A z^4 / 120 = 2.5e-6.
    ASSERT_NEAR(rig.y("d.y"), 3.0 * std::exp(-t / 0.1), 2.5e-6) << "t = " << t;
    sim.step();
  }
}

// Integral of a constant error, and gains changed live.
TEST(Pid, IntegratesAndRetunesLive) {
  Rig rig;
  rig.add("constant", "e", "value = 0.5\n");
  rig.add("pid", "c", "kp = 1.0\nki = 4.0\ninitial_i = 1.0\n");
  rig.connect("c", "u", "e.y");
  Simulation& sim = rig.build();
  sim.run_until(1.0);
  EXPECT_NEAR(rig.y("c.y"), 0.5 + 1.0 + 4.0 * 0.5 * 1.0, 1e-12);
  rig.set("c", "kp", {3.0});
  EXPECT_NEAR(rig.y("c.y"), 1.5 + 1.0 + 2.0, 1e-12);
}

// Reference 2 (unreachable: the command is limited to 1.5 and the plant's
// gain is 1) for 5 s, then 0.5, changed between steps like an instructor
// command. kp = ki = 2. The command is saturated from t = 0 to 5 in both
// cases, so there y = 1.5 (1 - e^-t) and e = 2 - y = 0.5 + 1.5 e^-t.
struct Windup {
  double i_at_5 = 0;       // integral term at t = 5
  double stuck_s = 0;      // time after t = 5 the command stays at its upper limit
  double settle_s = 0;     // time after t = 5 until y stays within 0.02 of 0.5
  double worst_recovery = 0;  // largest |y - analytic linear recovery| (protected case)
};

Windup run_windup(double kb) {
  Rig rig;
  rig.add("constant", "ref", "value = 2.0\n");
  closed_loop(rig, "kp = 2.0\nki = 2.0\ny_min = -1.5\ny_max = 1.5\nkb = " + std::to_string(kb) + "\n");
  Simulation& sim = rig.build();
  Windup w;
  sim.run_until(5.0);
  const int io = sim.diagram().continuous_offset(*sim.diagram().find_block("pid"));
  w.i_at_5 = sim.x()[static_cast<size_t>(io)];
  rig.set("ref", "value", {0.5});
  // Once the command is inside its limits the loop is linear: with dy = y - 0.5,
  // di = i - 0.5: dy' = -3 dy + di, di' = -2 dy (poles -1, -2), so
  // dy = A e^-s + B e^-2s with A + B = dy0, -A - 2B = -3 dy0 + di0.
  const double y5 = 1.5 * (1.0 - std::exp(-5.0));
  const double dy0 = y5 - 0.5, di0 = w.i_at_5 - 0.5;
  const double B = -(dy0 + (-3.0 * dy0 + di0)), A = dy0 - B;
  double last_out = 5.0;
  bool stuck = true;
  while (sim.time_s() < 25.0) {
    const double s = sim.time_s() - 5.0;
    if (stuck && rig.y("pid.y") < 1.5) {
      stuck = false;
      w.stuck_s = s;
    }
    w.worst_recovery = std::max(
        w.worst_recovery, std::abs(rig.y("plant.y") - (0.5 + A * std::exp(-s) + B * std::exp(-2.0 * s))));
    if (std::abs(rig.y("plant.y") - 0.5) > 0.02) last_out = sim.time_s();
    sim.step();
  }
  w.settle_s = last_out - 5.0;
  return w;
}

TEST(Pid, BackCalculationStopsWindupAndRecoversFaster) {
  const Windup off = run_windup(0.0);
  const Windup on = run_windup(4.0);
  const double e5 = 2.0 - 1.5 * (1.0 - std::exp(-5.0));
  // Unprotected: i = ki int_0^5 e dt = 2 [0.5 t + 1.5 (1 - e^-t)] at t = 5.
  EXPECT_NEAR(off.i_at_5, 2.0 * (2.5 + 1.5 * (1.0 - std::exp(-5.0))), 1e-6);
  // Protected: i' = ki e + kb (1.5 - kp e - i) = 4 (1.5 - 1.5 e - i), which
  // tracks 1.5 - 1.5 e (time constant 1/kb); with i(0) = 0:
  // i = 0.75 - 3 e^-t + 2.25 e^-4t.
  EXPECT_NEAR(on.i_at_5, 0.75 - 3.0 * std::exp(-5.0) + 2.25 * std::exp(-20.0), 1e-7);
  EXPECT_NEAR(on.i_at_5, 1.5 - 1.5 * e5, 0.01);  // the quasi-steady value
  // Unprotected after the drop: the command holds 1.5, y stays near 1.5,
  // e = -1 + d e^-s (d = 1.5 e^-5) and v = 2 e + i = i5 - 2 + 2d - 2s, which
  // falls to 1.5 at s = (i5 - 3.5 + 2d)/2 = 2.25 s exactly.
  EXPECT_NEAR(off.stuck_s, 2.25, 0.0101);
  // Protected: the command leaves the limit at once and y follows the linear
  // closed-loop recovery.
  EXPECT_EQ(on.stuck_s, 0.0);
  EXPECT_LT(on.worst_recovery, 1e-6);
  // The wound-up integral costs the unprotected loop its stuck time in settling.
  EXPECT_GT(off.settle_s, on.settle_s + 2.0);
}

TEST(Pid, DeclaresFeedthroughAndStates) {
  auto b = make_block("pid", "p", "kp = 1.0\n");
  EXPECT_TRUE(b->inputs()[0].feedthrough);
  EXPECT_EQ(b->num_continuous_states(), 2);
  for (const auto& p : b->params()) {
    if (p.name == "initial_i") continue;
    EXPECT_TRUE(p.tunable) << p.name;
  }
}

TEST(Pid, BadInput) {
  EXPECT_LOAD_ERROR("pid", "kp = 1.0\nkd = 0.5\n", 1, "tau_d_s", "derivative filter", "nothing");
  EXPECT_LOAD_ERROR("pid", "kd = 0.5\ntau_d_s = 0.001\n", 2, "tau_d_s", "half the base step", "0.001");
  EXPECT_LOAD_ERROR("pid", "tau_d_s = -1.0\n", 1, "tau_d_s", "a positive number", "-1");
  EXPECT_LOAD_ERROR("pid", "y_min = 1.0\ny_max = -1.0\n", 2, "y_max", "above y_min", "-1");
  EXPECT_LOAD_ERROR("pid", "kb = -2.0\n", 1, "kb", "zero or more", "-2");
  EXPECT_LOAD_ERROR("pid", "kp = \"fast\"\n", 1, "kp", "number", "fast");
}

}  // namespace
}  // namespace pheagle::test
