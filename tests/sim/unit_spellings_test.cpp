// Issue 15, items 5 and 6: unit strings accept the common spellings and an
// unknown one is refused with the list of known units; an unknown key gets
// the nearest known key as a suggestion, and a misspelt required key is
// reported as the misspelling instead of "found nothing".
#include <gtest/gtest.h>

#include "support/input_error_text.h"

#include "sim/config.h"
#include "sim/input_error.h"
#include "sim/nearest_key.h"
#include "sim/units.h"

namespace pheagle {
namespace {

std::string error_of(const std::function<void()>& f) { return testing::input_error_text(f); }

TEST(UnitSpellings, CommonSpellingsReadAsTheCanonicalUnit) {
  struct Case {
    const char* text;
    double value;
    const char* unit;
  };
  for (const Case& c : {Case{"2 degree", 2, "deg"}, Case{"2 degrees", 2, "deg"}, Case{"3 rad/sec", 3, "rad/s"},
                        Case{"10 deg/sec", 10, "deg/s"}, Case{"5 knots", 5, "kt"}, Case{"100 feet", 100, "ft"},
                        Case{"1 metre", 1, "m"}, Case{"2 seconds", 2, "s"}, Case{"7 lbs", 7, "lbf"}}) {
    const auto q = parse_quantity(c.text);
    ASSERT_TRUE(q) << c.text;
    EXPECT_EQ(q->value, c.value) << c.text;
    EXPECT_EQ(q->unit, c.unit) << c.text;
  }
  const Config t = Config::parse("a = \"90 degrees\"\nr = \"57.29577951308232 deg/sec\"\n", "t.toml");
  EXPECT_NEAR(t.number("a", "rad"), 1.5707963267948966, 1e-15);
  EXPECT_NEAR(t.number("r", "rad/s"), 1.0, 1e-15);
}

TEST(UnitSpellings, AnUnknownUnitIsRefusedWithTheKnownOnes) {
  const Config t = Config::parse("a = \"2 degs\"\n", "t.toml");
  const std::string e = error_of([&] { (void)t.number("a", "rad"); });
  EXPECT_NE(e.find("t.toml:1:5"), std::string::npos) << e;
  EXPECT_NE(e.find("known unit"), std::string::npos) << e;
  EXPECT_NE(e.find("rad, deg, ft"), std::string::npos) << e;
}

TEST(NearestKey, SwapsAndSingleEditsAreFoundFarWordsAreNot) {
  EXPECT_EQ(edit_distance("amplitdue", "amplitude"), 1);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);  // the textbook case
  EXPECT_EQ(nearest_key("amplitdue", {"at_s", "amplitude", "offset"}).value(), "amplitude");
  EXPECT_EQ(nearest_key("durration_s", {"dt_s", "duration_s"}).value(), "duration_s");
  EXPECT_FALSE(nearest_key("colour", {"dt_s", "solver"}));
}

TEST(NearestKey, UnknownKeysSuggestTheNearestKnownKey) {
  const Config t = Config::parse("dt_s = 0.01\nsolvr = \"rk4\"\n", "t.toml");
  (void)t.number("dt_s", 0.01, "s");
  (void)t.string("solver", "rk4");
  const std::string e = error_of([&] { t.check_all_used(); });
  EXPECT_NE(e.find("t.toml:2:9"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'solver'?"), std::string::npos) << e;
}

TEST(NearestKey, AMisspeltRequiredKeyIsReportedAsTheMisspelling) {
  const Config t = Config::parse("type = \"step\"\namplitdue = \"2 deg\"\n", "t.toml");
  (void)t.string("type");
  const std::string e = error_of([&] { (void)t.number("amplitude", "rad"); });
  EXPECT_NE(e.find("t.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key 'amplitdue'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'amplitude'?"), std::string::npos) << e;
  EXPECT_EQ(e.find("found nothing"), std::string::npos) << e;
}

}  // namespace
}  // namespace pheagle
