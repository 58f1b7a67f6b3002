// What `pheagle sweep` reads from its options: numbers with units, and an
// amplitude that is about a degree of surface when none is given (issue 15:
// the old default, a bare 1, flew 57 deg of elevator).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "analysis/sweep.h"
#include "sim/input_error.h"
#include "sim/option_quantity.h"

namespace pheagle::analysis {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(SweepOptions, QuantitiesConvertToTheOptionsUnit) {
  EXPECT_NEAR(parse_option_quantity("1 deg", "rad", "--amplitude"), kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(parse_option_quantity("0.02", "rad", "--amplitude"), 0.02);  // bare: the help's unit
  EXPECT_NEAR(parse_option_quantity("2 Hz", "rad/s", "--w1"), 4.0 * std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(parse_option_quantity("1 min", "s", "--duration"), 60.0);
  EXPECT_DOUBLE_EQ(parse_option_quantity("20 ms", "s", "--dt"), 0.02);
}

TEST(SweepOptions, WrongDimensionOrNoNumberNamesTheOption) {
  try {
    parse_option_quantity("3 ft", "rad", "--amplitude");
    FAIL() << "a length accepted as an angle";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--amplitude"), std::string::npos) << m;
    EXPECT_NE(m.find("convertible to rad"), std::string::npos) << m;
    EXPECT_NE(m.find("'ft'"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_option_quantity("one degree", "rad", "--amplitude"), InputError);
}

TEST(SweepOptions, DefaultAmplitudeIsADegreeOrTwoOfSurface) {
  EXPECT_NEAR(*default_sweep_amplitude("elevator", false), 1.0 * kDeg, 1e-15);
  EXPECT_NEAR(*default_sweep_amplitude("aileron", false), 2.0 * kDeg, 1e-15);
  EXPECT_NEAR(*default_sweep_amplitude("rudder", false), 2.0 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(*default_sweep_amplitude("throttle", false), 0.05);
  EXPECT_NEAR(*default_sweep_amplitude("stab", true), 1.0 * kDeg, 1e-15);
  EXPECT_FALSE(default_sweep_amplitude("thrust_lbf", false).has_value());
  // The default is a small perturbation: well under the 0.5 rad a bare angle
  // is warned about, and under 3 deg for every surface.
  for (const char* c : {"elevator", "aileron", "rudder"}) EXPECT_LT(*default_sweep_amplitude(c, false), 3.0 * kDeg);
}

}  // namespace
}  // namespace pheagle::analysis
