// The feel family: every type builds from its help example and documents
// every port and parameter; a diagram of all three steps without allocating.
#include <gtest/gtest.h>

#include "control/control_test_util.h"
#include "support/allocation_counter.h"

namespace pheagle::test {
namespace {

TEST(FeelRegistry, EveryTypeBuildsFromItsExampleAndIsDocumented) {
  for (const char* name : {"feel_axis", "stick_shaker", "stick_model"}) {
    const BlockType* t = all_blocks().find(name);
    ASSERT_NE(t, nullptr) << name;
    EXPECT_EQ(t->category, "feel") << name;
    EXPECT_FALSE(t->summary.empty()) << name;
    EXPECT_FALSE(t->equations.empty()) << name;
    std::unique_ptr<Block> b;
    ASSERT_NO_THROW(b = make_block(name, "example", t->example)) << name << ":\n" << t->example;
    EXPECT_EQ(b->type(), name);
    for (const auto& p : b->inputs()) EXPECT_FALSE(p.doc.empty()) << name << "." << p.name;
    for (const auto& p : b->outputs()) EXPECT_FALSE(p.doc.empty()) << name << "." << p.name;
    for (const auto& p : b->params()) EXPECT_FALSE(p.doc.empty()) << name << " param " << p.name;
  }
}

TEST(FeelNoAllocation, StickFeelAndShakerStepWithoutAllocating) {
  Rig rig;
  rig.add("constant", "pilot", "value = 5.0\n");
  rig.add("constant", "alpha", "value = 0.3\n");
  rig.add("constant", "beep", "value = 1.0\n");
  rig.add("stick_model", "stick", "damping_lbf_s_per_travel = 0.5\n");
  rig.add("feel_axis", "feel", "axis = \"pitch\"\nbreakout_lbf = 1.0\nspring_lbf_per_in = 2.0\n"
                               "inertia_lbf_s2_per_travel = 0.001\n");
  rig.add("stick_shaker", "shaker", "alpha_stall_rad = 0.3\n");
  rig.connect("stick", "motor_force_lbf", "feel.force_lbf");
  rig.connect("stick", "pilot_force_lbf", "pilot.y");
  rig.connect("feel", "position", "stick.position");
  rig.connect("feel", "rate_1ps", "stick.rate_1ps");
  rig.connect("feel", "trim_beep", "beep.y");
  rig.connect("feel", "cue_lbf", "shaker.cue_lbf");
  rig.connect("shaker", "alpha_rad", "alpha.y");
  Simulation& sim = rig.build();
  sim.step();
  testing::AllocationCounter counter;
  for (int i = 0; i < 500; ++i) ASSERT_TRUE(sim.step());
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(rig.y("shaker.shaker_on"), 1.0);  // the shaker path ran
}

}  // namespace
}  // namespace pheagle::test
