// Every count in a scenery file has a documented limit (issue 12, item 4):
// 200 forests of 20,000 trees took more than 6 GB. Also: a scenery path that
// is not a file, and a non-finite heading's designator.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "render/scenery.h"
#include "sim/input_error.h"
#include "support/input_error_text.h"

namespace pheagle {
namespace {

std::string error_of(const std::string& toml) {
  return testing::input_error_text([&] { parse_scenery(toml, "s.toml"); });
}

std::string forests(int n, int trees) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "[[forest]]\ncount = " + std::to_string(trees) + "\n";
  return s;
}

TEST(SceneryLimits, TreesAreCappedForAllForestsTogether) {
  EXPECT_EQ(error_of(forests(2, 20000)), "");
  const std::string e = error_of(forests(3, 20000));
  EXPECT_NE(e.find("s.toml:6"), std::string::npos) << e;  // the third forest's count
  EXPECT_NE(e.find("at most 50000 trees"), std::string::npos) << e;
}

TEST(SceneryLimits, EachSectionHasAMaximumCount) {
  std::string hills;
  for (int i = 0; i <= kMaxSceneryHills; ++i) hills += "[[hill]]\n";
  const std::string e = error_of(hills);
  EXPECT_NE(e.find("at most 256 [[hill]] tables"), std::string::npos) << e;
  std::string runways;
  for (int i = 0; i <= kMaxSceneryRunways; ++i) runways += "[[runway]]\n";
  EXPECT_NE(error_of(runways).find("at most 16 [[runway]]"), std::string::npos);
}

TEST(SceneryLimits, ADeviceIsNotASceneryFile) {
  try {
    load_scenery("/dev/zero");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("character device"), std::string::npos) << e.what();
  }
}

TEST(SceneryLimits, ANonFiniteHeadingHasAFixedDesignator) {
  EXPECT_EQ(runway_designator(std::numeric_limits<double>::quiet_NaN()), "36");
  EXPECT_EQ(runway_designator(92), "09");
}

}  // namespace
}  // namespace pheagle
