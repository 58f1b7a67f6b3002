// The double-to-integer conversions every index and readout uses: defined
// for NaN, infinities and values beyond the integer's range (issue 12).
#include "sim/finite_cast.h"

#include <gtest/gtest.h>

#include <limits>

namespace pheagle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(FiniteCast, ClampedIntTruncatesInsideAndClampsOutside) {
  EXPECT_EQ(clamped_int(3.9, 0, 11, -1), 3);
  EXPECT_EQ(clamped_int(-0.5, 0, 11, -1), 0);
  EXPECT_EQ(clamped_int(1e300, 0, 11, -1), 11);
  EXPECT_EQ(clamped_int(kInf, 0, 11, -1), 11);
  EXPECT_EQ(clamped_int(-kInf, 0, 11, -1), 0);
  EXPECT_EQ(clamped_int(kNaN, 0, 11, 7), 7);
  static_assert(clamped_int(2.5, 0, 3, 0) == 2);
}

TEST(FiniteCast, RoundedIfRepresentableRefusesWhatHasNoExactInteger) {
  EXPECT_EQ(rounded_if_representable(2.5).value(), 3);
  EXPECT_EQ(rounded_if_representable(-2.5).value(), -3);
  EXPECT_EQ(rounded_if_representable(9.0e15).value(), 9000000000000000);
  EXPECT_FALSE(rounded_if_representable(kNaN));
  EXPECT_FALSE(rounded_if_representable(kInf));
  EXPECT_FALSE(rounded_if_representable(1e300));
  EXPECT_FALSE(rounded_if_representable(-1e17));
}

TEST(FiniteCast, RoundedIntSaturates) {
  EXPECT_EQ(rounded_int(41.6, 0), 42);
  EXPECT_EQ(rounded_int(1e300, 0), std::numeric_limits<int>::max());
  EXPECT_EQ(rounded_int(-kInf, 0), std::numeric_limits<int>::min());
  EXPECT_EQ(rounded_int(kNaN, -9), -9);
}

}  // namespace
}  // namespace pheagle
