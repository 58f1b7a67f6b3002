// Every error names where the bad value was written (issue 12, item 9): a
// bad [record] signal was reported against "<input>", a bad --set against
// the scenario file it overrode, a missing subsystem file with neither.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/scenario.h"
#include "support/input_error_text.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;

const char* const kConstant = "[sim]\ndt_s = 0.01\nduration_s = 1\n[blocks.k]\ntype = \"constant\"\nvalue = 1\n";

fs::path scenario_file(const std::string& name, const std::string& text) {
  const auto d = fs::temp_directory_path() / "pheagle_error_places";
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return d / name;
}

TEST(ErrorPlaces, AnUnknownRecordSignalNamesTheRecordLine) {
  const auto f = scenario_file("rec.toml", std::string(kConstant) + "[record]\nsignals = [\"k.nope\"]\n");
  const std::string e = testing::input_error_text([&] { load_scenario(f, {}); });
  EXPECT_NE(e.find("rec.toml:8"), std::string::npos) << e;
  EXPECT_NE(e.find("k.nope"), std::string::npos) << e;
  EXPECT_EQ(e.find("<input>"), std::string::npos) << e;
}

TEST(ErrorPlaces, ABadSetIsBlamedOnTheSetArgument) {
  const auto f = scenario_file("set.toml", kConstant);
  const std::string e = testing::input_error_text([&] { load_scenario(f, {{"sim.dt_s", "-1"}}); });
  EXPECT_NE(e.find("--set sim.dt_s"), std::string::npos) << e;
  EXPECT_EQ(e.find("set.toml"), std::string::npos) << e;
}

TEST(ErrorPlaces, AMissingSubsystemFileNamesTheScenarioLine) {
  const auto f = scenario_file("sub.toml", std::string(kConstant) +
                                               "[blocks.s]\ntype = \"subsystem\"\nfile = \"no_such_sub.toml\"\n");
  const std::string e = testing::input_error_text([&] { load_scenario(f, {}); });
  EXPECT_NE(e.find("no_such_sub.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("named at " + f.string() + ":9"), std::string::npos) << e;
}

}  // namespace
}  // namespace pheagle
