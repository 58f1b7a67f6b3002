// The joystick / keyboard block in a diagram: registered and documented,
// scaled about the wired trim, sampled once per step (a sample published
// mid-step shows from the next step on), holding on disconnect, and the
// parameters it refuses.
#include "app/all_blocks.h"
#include "io/inceptor_block.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/diagram.h"
#include "sim/input_error.h"
#include "sim/simulation.h"

namespace pheagle {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::unique_ptr<Block> make(const std::string& type, const std::string& name, const std::string& body) {
  const BlockType* t = all_blocks().find(type);
  EXPECT_NE(t, nullptr) << type;
  const Config p = Config::parse(body, "test.toml");
  auto b = t->make(name, p, LoadContext{});
  p.check_all_used();
  return b;
}

struct Rig {
  std::unique_ptr<Simulation> sim;
  InceptorChannel channel;
  double value(const char* sig) const { return sim->signal(sig).data[0]; }
};

std::unique_ptr<Rig> rig(const std::string& type = "joystick") {
  auto r = std::make_unique<Rig>();
  DiagramBuilder b;
  b.add(make(type, "stick", "elevator_max_rad = \"20 deg\"\naileron_max_rad = \"10 deg\"\nrudder_max_rad = \"5 deg\"\n"));
  b.add(make("constant", "trim_e", "value = \"-3 deg\"\nunit = \"rad\"\n"));
  b.add(make("constant", "trim_t", "value = 0.6\nunit = \"1\"\n"));
  b.connect("stick", "trim_elevator_rad", "trim_e.y");
  b.connect("stick", "trim_throttle", "trim_t.y");
  r->sim = std::make_unique<Simulation>(b.build(0.01), SolverKind::rk4);
  // As the flight session does: the run, not the block, is given the channel.
  for (const HostBindingSlot& slot : r->sim->diagram().host_bindings("inceptor")) r->sim->bind_host(slot, &r->channel);
  r->sim->initialize();
  return r;
}

TEST(InceptorBlock, BothTypesAreRegisteredInTheIoFamily) {
  for (const char* t : {"joystick", "keyboard"}) {
    const BlockType* bt = all_blocks().find(t);
    ASSERT_NE(bt, nullptr) << t;
    EXPECT_EQ(bt->category, "io");
  }
}

TEST(InceptorBlock, ScalesTheSampleAboutTheTrimFromTheNextStepOn) {
  auto r = rig();
  EXPECT_DOUBLE_EQ(r->value("stick.elevator_rad"), -3 * kDeg);  // centre stick = trim
  EXPECT_DOUBLE_EQ(r->value("stick.throttle"), 0.6);
  EXPECT_DOUBLE_EQ(r->value("stick.connected_flag"), 0.0);  // nothing sampled yet

  InceptorSample s;
  s.connected = true;
  s.elevator = 0.5;
  s.aileron = -1;
  s.rudder = 1;  // right pedal
  s.sequence = 7;
  r->channel.publish(s);
  // Published between steps: sampled by this step's update, flown from t1.
  ASSERT_TRUE(r->sim->step());
  EXPECT_NEAR(r->value("stick.elevator_rad"), -3 * kDeg + 0.5 * 20 * kDeg, 1e-15);
  EXPECT_NEAR(r->value("stick.aileron_rad"), -10 * kDeg, 1e-15);
  EXPECT_NEAR(r->value("stick.rudder_rad"), -5 * kDeg, 1e-15);  // nose right = negative rudder
  EXPECT_DOUBLE_EQ(r->value("stick.throttle"), 0.6);            // lever not moved: trim
  EXPECT_DOUBLE_EQ(r->value("stick.connected_flag"), 1.0);
  EXPECT_DOUBLE_EQ(r->value("stick.sample_seq"), 7.0);

  s.throttle = 0.9;
  s.throttle_valid = true;
  s.elevator_trim = 0.5;
  r->channel.publish(s);
  ASSERT_TRUE(r->sim->step());
  EXPECT_DOUBLE_EQ(r->value("stick.throttle"), 0.9);
  EXPECT_NEAR(r->value("stick.elevator_rad"), -3 * kDeg + 10 * kDeg + 0.5 * 10 * kDeg, 1e-15);
}

TEST(InceptorBlock, DisconnectHoldsTheLastControlsAndClearsTheFlag) {
  auto r = rig("keyboard");
  InceptorSample s;
  s.connected = true;
  s.aileron = 0.25;
  r->channel.publish(s);
  ASSERT_TRUE(r->sim->step());
  s.connected = false;
  s.aileron = 0.0;  // whatever a dead device says is not flown
  r->channel.publish(s);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(r->sim->step());
  EXPECT_NEAR(r->value("stick.aileron_rad"), 0.25 * 10 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(r->value("stick.connected_flag"), 0.0);
}

TEST(InceptorBlock, NonFiniteSamplesAreNotFlown) {
  auto r = rig();
  InceptorSample s;
  s.connected = true;
  s.elevator = std::nan("");
  r->channel.publish(s);
  ASSERT_TRUE(r->sim->step());
  EXPECT_DOUBLE_EQ(r->value("stick.elevator_rad"), -3 * kDeg);
  EXPECT_DOUBLE_EQ(r->value("stick.connected_flag"), 0.0);
}

TEST(InceptorBlock, FeelParametersAreTunableBetweenSteps) {
  auto r = rig();
  InceptorSample s;
  s.connected = true;
  s.elevator = 1;
  r->channel.publish(s);
  ASSERT_TRUE(r->sim->step());
  const double v = 30 * kDeg;
  r->sim->set_param("stick", "elevator_max_rad", std::span<const double>(&v, 1));
  r->sim->reevaluate();
  EXPECT_NEAR(r->value("stick.elevator_rad"), -3 * kDeg + 30 * kDeg, 1e-15);
}

TEST(InceptorBlock, DeclaresOneInceptorBindingAndUnboundHoldsCentre) {
  auto r = rig();
  const auto slots = r->sim->diagram().host_bindings("inceptor");
  ASSERT_EQ(slots.size(), 1u);
  EXPECT_EQ(slots[0].block, r->sim->diagram().find_block("stick"));
  // A second run of the same diagram, never bound: centre stick, not connected.
  Simulation unbound(r->sim->shared_diagram(), SolverKind::rk4);
  unbound.initialize();
  InceptorSample s;
  s.connected = true;
  s.elevator = 1;
  r->channel.publish(s);
  ASSERT_TRUE(r->sim->step());
  ASSERT_TRUE(unbound.step());
  EXPECT_NEAR(r->value("stick.elevator_rad"), -3 * kDeg + 20 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(unbound.signal("stick.elevator_rad").data[0], -3 * kDeg);
  EXPECT_DOUBLE_EQ(unbound.signal("stick.connected_flag").data[0], 0.0);
}

TEST(InceptorBlock, RejectsDeflectionLimitsOutsideZeroToSixtyDegrees) {
  const BlockType* t = all_blocks().find("joystick");
  ASSERT_NE(t, nullptr);
  for (const char* body : {"elevator_max_rad = \"-5 deg\"\n", "\n\naileron_max_rad = \"90 deg\"\n"}) {
    const Config p = Config::parse(body, "stick.toml");
    try {
      t->make("s", p, LoadContext{});
      FAIL() << body;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("stick.toml"), std::string::npos) << m;
      EXPECT_NE(m.find("from 0 to 60 deg"), std::string::npos) << m;
      EXPECT_NE(m.find("deg"), std::string::npos) << m;
      EXPECT_GT(e.where().line, 0) << m;
    }
  }
}

}  // namespace
}  // namespace pheagle
