// A bare number where an angle is read is radians (issue 15, item 4):
// `amplitude = -2` flew -114.6 deg of elevator with no word. Beyond 0.5 rad
// the loader warns once, at the place it was written, with the value in
// degrees and the fix. The degrees are 180/pi times the number, computed here.
#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <sstream>
#include <string>

#include "app/scenario.h"

namespace pheagle {
namespace {

class BareAngleWarning : public ::testing::Test {
 protected:
  void SetUp() override {
    previous_ = spdlog::default_logger();
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::ostream_sink_mt>(log_)));
  }
  void TearDown() override { spdlog::set_default_logger(previous_); }
  std::string load(const std::string& inputs) {
    load_scenario_text("[sim]\nduration_s = 1\n[aircraft]\nsad = \"navion.sad\"\n[inputs]\n" + inputs, "scenario.toml", ".");
    return log_.str();
  }
  std::ostringstream log_;
  std::shared_ptr<spdlog::logger> previous_;
};

TEST_F(BareAngleWarning, ABareAmplitudeBeyondHalfARadianIsShownInDegreesWithTheFix) {
  const std::string log = load("elevator = { type = \"step\", at_s = 1, amplitude = -2 }\n");
  // Line 6 of the text above; the value starts at column 51.
  EXPECT_NE(log.find("scenario.toml:6:51: amplitude = -2 is a bare angle in rad (-114.6 deg); "
                     "write \"-2 deg\" if degrees were meant"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("bare angle", log.find("bare angle") + 1), std::string::npos) << "warned once: " << log;
}

TEST_F(BareAngleWarning, AQuotedNumberWithoutAUnitIsBareToo) {
  EXPECT_NE(load("aileron = { type = \"step\", at_s = 1, amplitude = \"0.7\" }\n").find("(40.1 deg)"), std::string::npos)
      << log_.str();
}

TEST_F(BareAngleWarning, SmallRadiansAndValuesWithAUnitAreNotWarnedAbout) {
  EXPECT_EQ(load("elevator = { type = \"step\", at_s = 1, amplitude = -0.035 }\n"
                 "aileron = { type = \"step\", at_s = 1, amplitude = \"-10 deg\" }\n"
                 "rudder = { type = \"step\", at_s = 1, amplitude = \"0.6 rad\" }\n")
                .find("bare angle"),
            std::string::npos)
      << log_.str();
}

TEST_F(BareAngleWarning, ANonAngleBeyondHalfIsNotAnAngle) {
  EXPECT_EQ(load("throttle = { type = \"step\", at_s = 1, amplitude = 0.9 }\n").find("bare angle"), std::string::npos)
      << log_.str();
}

}  // namespace
}  // namespace pheagle
