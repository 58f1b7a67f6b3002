// The actuator block against analytic ramps: a rate-limited step is a ramp at
// the rate limit and then the first-order exponential; a command beyond the
// position limit parks the actuator exactly on the limit, and it leaves the
// limit as soon as the command comes back (no windup).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <span>

#include "app/all_blocks.h"
#include "fdm/actuator.h"
#include "sim/config.h"
#include "sim/diagram.h"
#include "sim/simulation.h"
#include "sim/units.h"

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

std::unique_ptr<Block> make(const std::string& toml) {
  const Config cfg = Config::parse(toml, "test.toml");
  auto b = all_blocks().find("actuator")->make("act", cfg, LoadContext{});
  cfg.check_all_used();
  return b;
}

std::string error_of(const std::string& toml) {
  try {
    make(toml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::unique_ptr<Simulation> run(std::unique_ptr<Block> act, std::function<double(double)> cmd, double dt,
                                SolverKind solver = SolverKind::rk4) {
  DiagramBuilder b;
  b.add(std::move(act));
  b.add(std::make_unique<TestSignal>("cmd", std::move(cmd)));
  b.connect("act", "cmd", "cmd.y");
  auto sim = std::make_unique<Simulation>(b.build(dt), solver);
  sim->initialize();
  return sim;
}

constexpr const char* kServo =
    "unit = \"deg\"\ntau = \"0.05 s\"\nmin = \"-25 deg\"\nmax = \"25 deg\"\nrate_max = \"60 deg/s\"\n";

TEST(LinearActuator, RateLimitedStepIsARampThenAnExponential) {
  // Step of 10 deg: (cmd - pos)/tau exceeds 60 deg/s until cmd - pos = 3 deg,
  // so pos = 60 t up to t1 = 7/60 s, then pos = 10 - 3 e^{-(t - t1)/tau}.
  auto sim = run(make(kServo), [](double) { return 10.0; }, 0.0005);
  const double t1 = 7.0 / 60.0;
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(sim->step());
    const double t = sim->time_s();
    const double exact = t <= t1 ? 60.0 * t : 10.0 - 3.0 * std::exp(-(t - t1) / 0.05);
    worst = std::max(worst, std::abs(sim->signal("act.pos").data[0] - exact));
    const double rate = sim->signal("act.rate").data[0];
    ASSERT_LE(rate, 60.0 + 1e-12);
  }
  // Only the step that straddles the corner t1 is not integrated exactly.
  EXPECT_LT(worst, 1e-4);
  EXPECT_EQ(sim->signal("act.pos").unit, "deg");
  EXPECT_EQ(sim->signal("act.rate").unit, "deg/s");
}

TEST(LinearActuator, SaturatesExactlyAtThePositionLimitAndLeavesWithoutWindup) {
  // cmd 40 deg for 1 s then -5 deg: ramps at 60 deg/s to 25 deg (t = 5/12 s),
  // sits at 25, then leaves immediately at -60 deg/s when the command drops.
  auto sim = run(make(kServo), [](double t) { return t < 1.0 ? 40.0 : -5.0; }, 0.001, SolverKind::euler);
  ASSERT_TRUE(sim->run_until(0.2));
  EXPECT_NEAR(sim->signal("act.pos").data[0], 12.0, 1e-9);  // on the ramp
  ASSERT_TRUE(sim->run_until(0.6));
  EXPECT_EQ(sim->signal("act.pos").data[0], 25.0);  // clamped exactly
  EXPECT_EQ(sim->signal("act.rate").data[0], 0.0);
  ASSERT_TRUE(sim->run_until(1.0));
  EXPECT_EQ(sim->signal("act.pos").data[0], 25.0);
  ASSERT_TRUE(sim->run_until(1.1));
  // 0.1 s after the drop: 25 - 60 * 0.1 (the first step after t = 1 s starts the ramp).
  EXPECT_NEAR(sim->signal("act.pos").data[0], 19.0, 1e-9);
}

TEST(LinearActuator, LiveLimitsActWithinTheTravelAtLoad) {
  // A live max narrows the travel (the output and the push stop there); one
  // beyond the travel at load is clamped to it (the projection after each
  // step knows only that travel).
  auto sim = run(make(kServo), [](double) { return 40.0; }, 0.001, SolverKind::euler);
  const double narrow = 10.0, wide = 30.0;
  sim->set_param("act", "max", std::span<const double>(&narrow, 1));
  ASSERT_TRUE(sim->run_until(0.5));
  EXPECT_EQ(sim->signal("act.pos").data[0], 10.0);
  EXPECT_EQ(sim->signal("act.rate").data[0], 0.0);
  sim->set_param("act", "max", std::span<const double>(&wide, 1));
  EXPECT_EQ(sim->param("act", "max")[0], 25.0);
  ASSERT_TRUE(sim->run_until(1.0));
  EXPECT_EQ(sim->signal("act.pos").data[0], 25.0);
}

TEST(LinearActuator, SmallCommandsAreAFirstOrderLag) {
  // Inside the limits: pos = c (1 - e^{-t/tau}).
  auto sim = run(make(kServo), [](double) { return 1.0; }, 0.001);
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(sim->step());
    ASSERT_NEAR(sim->signal("act.pos").data[0], 1 - std::exp(-sim->time_s() / 0.05), 1e-9);
  }
}

TEST(LinearActuator, UnitsConvertAtLoad) {
  auto blk = make("unit = \"rad\"\ntau = 0.1\nmax = \"10 deg\"\nmin = \"-10 deg\"\nrate_max = \"30 deg/s\"\n");
  const auto& a = dynamic_cast<const Actuator&>(*blk);
  EXPECT_NEAR(a.params().max, 10 * kRadPerDeg, 1e-15);
  EXPECT_NEAR(a.params().rate_max, 30 * kRadPerDeg, 1e-15);
  EXPECT_DOUBLE_EQ(a.params().tau_s, 0.1);
}

TEST(LinearActuator, PureRateLaw) {
  ActuatorParams p;
  p.tau_s = 0.1;
  p.min = -1;
  p.max = 1;
  p.rate_max = 2;
  EXPECT_DOUBLE_EQ(actuator_rate(p, 0.1, 0.0), 1.0);   // linear
  EXPECT_DOUBLE_EQ(actuator_rate(p, 5.0, 0.0), 2.0);   // rate limited
  EXPECT_DOUBLE_EQ(actuator_rate(p, -5.0, 0.0), -2.0);
  EXPECT_DOUBLE_EQ(actuator_rate(p, 5.0, 1.0), 0.0);   // on the upper limit, pushing out
  EXPECT_DOUBLE_EQ(actuator_rate(p, 0.9, 1.0), -1.0);  // on the limit, coming back in
  EXPECT_DOUBLE_EQ(actuator_clamp(p, 1.5), 1.0);
  EXPECT_DOUBLE_EQ(actuator_clamp(p, -1.5), -1.0);
}

// ---- bad input ----

TEST(LinearActuatorInput, TimeConstantPositive) {
  const std::string e = error_of("tau = -0.1\n");
  EXPECT_NE(e.find("test.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("'tau'"), std::string::npos) << e;
  EXPECT_NE(e.find("positive"), std::string::npos) << e;
  EXPECT_NE(e.find("-0.1"), std::string::npos) << e;
}

TEST(LinearActuatorInput, MaxAboveMin) {
  const std::string e = error_of("unit = \"deg\"\ntau = 0.1\nmin = \"5 deg\"\nmax = \"-5 deg\"\n");
  EXPECT_NE(e.find("test.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("'max'"), std::string::npos) << e;
  EXPECT_NE(e.find("above min"), std::string::npos) << e;
  EXPECT_NE(e.find("\"-5 deg\""), std::string::npos) << e;
}

TEST(LinearActuatorInput, RateLimitPositive) {
  const std::string e = error_of("tau = 0.1\nrate_max = \"0 deg/s\"\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'rate_max'"), std::string::npos) << e;
  EXPECT_NE(e.find("\"0 deg/s\""), std::string::npos) << e;
}

TEST(LinearActuatorInput, InitialPositionInsideLimits) {
  const std::string e = error_of("tau = 0.1\nmin = -1\nmax = 1\nx0 = 2\n");
  EXPECT_NE(e.find("test.toml:4"), std::string::npos) << e;
  EXPECT_NE(e.find("'x0'"), std::string::npos) << e;
  EXPECT_NE(e.find("within [min, max]"), std::string::npos) << e;
}

TEST(LinearActuatorInput, UnknownUnit) {
  const std::string e = error_of("unit = \"furlong\"\ntau = 0.1\n");
  EXPECT_NE(e.find("test.toml:1"), std::string::npos) << e;
  EXPECT_NE(e.find("'unit'"), std::string::npos) << e;
  EXPECT_NE(e.find("\"furlong\""), std::string::npos) << e;
}

TEST(LinearActuatorInput, LimitInAnIncompatibleUnit) {
  const std::string e = error_of("unit = \"deg\"\ntau = 0.1\nmax = \"3 ft\"\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("'max'"), std::string::npos) << e;
}

}  // namespace
}  // namespace pheagle
