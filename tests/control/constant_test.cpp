#include <gtest/gtest.h>

#include "control_test_util.h"

namespace pheagle::test {
namespace {

TEST(Constant, OutputsItsValueWithUnitConversionAndIsTunable) {
  Rig rig;
  rig.add("constant", "c", "value = [\"180 deg\", 1.5]\nunit = \"rad\"\n");
  rig.build();
  EXPECT_NEAR(rig.y("c.y", 0), 3.14159265358979323846, 1e-15);
  EXPECT_EQ(rig.y("c.y", 1), 1.5);
  rig.set("c", "value", {7.0, 8.0});
  EXPECT_EQ(rig.y("c.y", 0), 7.0);
  EXPECT_EQ(rig.y("c.y", 1), 8.0);
  rig.sim->step();
  EXPECT_EQ(rig.y("c.y", 1), 8.0);
}

TEST(Constant, HasNoInputs) {
  auto b = make_block("constant", "c", "value = 1.0\n");
  EXPECT_TRUE(b->inputs().empty());
  EXPECT_FALSE(b->outputs()[0].direct);
}

TEST(Constant, ValueIsThePerturbationParameter) {
  // It adds exactly to y: linearization and trim move the signal through it.
  auto b = make_block("constant", "c", "value = [1.0, 2.0]\n");
  EXPECT_GE(b->param_index("value"), 0);
  EXPECT_EQ(b->perturbation_param(), b->param_index("value"));
}

TEST(Constant, BadInput) {
  EXPECT_LOAD_ERROR("constant", "unit = \"rad\"\n", 1, "value", "array of numbers", "nothing");
  EXPECT_LOAD_ERROR("constant", "value = []\n", 1, "value", "non-empty", "[]");
  EXPECT_LOAD_ERROR("constant", "value = 1.0\nunit = \"parsec\"\n", 2, "unit", "a unit known", "parsec");
}

}  // namespace
}  // namespace pheagle::test
