#include <gtest/gtest.h>

#include "control/dead_band.h"
#include "control_test_util.h"

namespace pheagle::test {
namespace {

TEST(DeadBand, PiecewiseFunctionIsContinuous) {
  EXPECT_EQ(dead_band(0.0, -1.0, 2.0), 0.0);
  EXPECT_EQ(dead_band(2.0, -1.0, 2.0), 0.0);
  EXPECT_EQ(dead_band(-1.0, -1.0, 2.0), 0.0);
  EXPECT_EQ(dead_band(3.5, -1.0, 2.0), 1.5);
  EXPECT_EQ(dead_band(-4.0, -1.0, 2.0), -3.0);
}

TEST(DeadBand, WidthIsCentredAndInUnits) {
  Rig rig;
  rig.source("ramp", [](double t) { return t - 1.0; });
  rig.add("dead_band", "d", "width = 1.0\n");
  rig.connect("d", "u", "ramp.y");
  Simulation& sim = rig.build();
  for (int k = 0; k <= 200; ++k) {
    const double u = sim.time_s() - 1.0;
    const double expect = u > 0.5 ? u - 0.5 : (u < -0.5 ? u + 0.5 : 0.0);
    ASSERT_NEAR(rig.y("d.y"), expect, 1e-15);
    sim.step();
  }
  auto b = make_block("dead_band", "d", "start = \"-2 deg\"\nend = \"4 deg\"\nunit = \"rad\"\n");
  EXPECT_NEAR(b->params()[0].initial[0], -2.0 * M_PI / 180.0, 1e-16);
  EXPECT_NEAR(b->params()[1].initial[0], 4.0 * M_PI / 180.0, 1e-16);
}

TEST(DeadBand, BadInput) {
  EXPECT_LOAD_ERROR("dead_band", "start = 1.0\nend = 0.0\n", 2, "end", "not below start", "0");
  EXPECT_LOAD_ERROR("dead_band", "width = -1.0\n", 1, "width", "zero or more", "-1");
  EXPECT_LOAD_ERROR("dead_band", "width = 1.0\nstart = 0.0\n", 1, "width", "not both", "1");
  EXPECT_LOAD_ERROR("dead_band", "start = 0.0\n", 1, "end", "both start and end", "nothing");
}

}  // namespace
}  // namespace pheagle::test
