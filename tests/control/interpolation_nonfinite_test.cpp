// Table look-ups fed NaN, infinities and 1e300 (issue 12, item 1): the
// segment index stays inside the table, a NaN input gives a NaN output (the
// run's non-finite check then names it), an infinite one the end value when
// clamped.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/interpolation.h"

namespace pheagle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const double kB[] = {-1.0, 0.0, 2.0, 5.0};
const double kV[] = {3.0, 1.0, 2.0, -4.0};

TEST(InterpolationNonFinite, SegmentIndexStaysInsideForEveryInput) {
  for (double x : {kNaN, kInf, -kInf, 1e300, -1e300, std::numeric_limits<double>::denorm_min()}) {
    for (bool clamp : {true, false}) {
      const Segment s = find_segment(kB, 4, x, clamp);
      EXPECT_GE(s.i, 0) << x;
      EXPECT_LE(s.i, 2) << x;
    }
  }
}

TEST(InterpolationNonFinite, NaNInIsNaNOut) {
  EXPECT_TRUE(std::isnan(interpolate_1d(kB, kV, 4, kNaN, true)));
  EXPECT_TRUE(std::isnan(interpolate_1d(kB, kV, 4, kNaN, false)));
  const double rb[] = {0, 1}, cb[] = {0, 1}, t[] = {1, 2, 3, 4};
  EXPECT_TRUE(std::isnan(interpolate_2d(rb, 2, cb, 2, t, kNaN, 0.5, true)));
  EXPECT_TRUE(std::isnan(interpolate_2d(rb, 2, cb, 2, t, 0.5, kNaN, true)));
}

TEST(InterpolationNonFinite, ClampedInfinitiesGiveTheEndValues) {
  EXPECT_EQ(interpolate_1d(kB, kV, 4, kInf, true), -4.0);
  EXPECT_EQ(interpolate_1d(kB, kV, 4, -kInf, true), 3.0);
  EXPECT_EQ(interpolate_1d(kB, kV, 4, 1e300, true), -4.0);
  const double rb[] = {0, 1}, cb[] = {0, 1}, t[] = {1, 2, 3, 4};
  EXPECT_EQ(interpolate_2d(rb, 2, cb, 2, t, kInf, -kInf, true), 3.0);  // row 1, col 0
}

TEST(InterpolationNonFinite, ExtrapolatedHugeInputsFollowTheEndSlope) {
  // End slope -2 above 5: y(1e300) = -4 - 2 (1e300 - 5), i.e. -2e300.
  EXPECT_DOUBLE_EQ(interpolate_1d(kB, kV, 4, 1e300, false), -2e300);
  EXPECT_EQ(interpolate_1d(kB, kV, 4, kInf, false), -kInf);
}

}  // namespace
}  // namespace pheagle
