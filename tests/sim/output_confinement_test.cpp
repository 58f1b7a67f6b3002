// Outputs stay inside the output folder and errors echo what they found in
// bounded, harmless form (issue 12, item 6): record.file could be absolute or
// ../.. and write outside --out; a 2 MB token came back in full.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sim/input_error.h"
#include "sim/output_path.h"
#include "app/scenario.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;

TEST(OutputConfinement, OnlyRelativePathsWithoutDotDotAreConfined) {
  EXPECT_TRUE(is_confined_relative_path("run.csv"));
  EXPECT_TRUE(is_confined_relative_path("logs/run.csv"));
  EXPECT_TRUE(is_confined_relative_path("./run.csv"));
  EXPECT_FALSE(is_confined_relative_path(""));
  EXPECT_FALSE(is_confined_relative_path("/etc/passwd"));
  EXPECT_FALSE(is_confined_relative_path("/dev/full"));
  EXPECT_FALSE(is_confined_relative_path("../run.csv"));
  EXPECT_FALSE(is_confined_relative_path("a/../../run.csv"));
  EXPECT_FALSE(is_confined_relative_path("logs/"));
}

TEST(OutputConfinement, AScenarioRecordFileOutsideTheFolderIsRefusedAtItsLine) {
  const auto dir = fs::temp_directory_path() / "pheagle_confine_test";
  fs::create_directories(dir);
  std::ofstream(dir / "s.toml") << "[sim]\ndt_s = 0.01\nduration_s = 1\n[blocks.k]\ntype = \"constant\"\nvalue = 1\n"
                                   "[record]\nfile = \"../../escape.csv\"\n";
  try {
    load_scenario((dir / "s.toml").string(), {});
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("s.toml:8"), std::string::npos) << m;
    EXPECT_NE(m.find("inside the output folder"), std::string::npos) << m;
  }
}

TEST(OutputConfinement, AnUnusableOutputFolderNamesItAndTheOption) {
  const auto file = fs::temp_directory_path() / "pheagle_confine_test" / "a_file";
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "x";
  try {
    prepare_output_folder(file / "sub", "--out");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--out"), std::string::npos) << m;
    EXPECT_NE(m.find((file / "sub").string()), std::string::npos) << m;
  }
}

TEST(EchoedToken, LongTokensAreCutAndSayTheirLength) {
  const std::string big(2'000'000, 'x');
  const std::string e = InputError(SourcePlace{"f", 1, 1}, "entry", "a number", big).what();
  EXPECT_LT(e.size(), 300u);
  EXPECT_NE(e.find("(2000000 characters in all)"), std::string::npos) << e;
}

TEST(EchoedToken, ControlAndBinaryBytesAreEscaped) {
  EXPECT_EQ(echoed_token("a\x1b[2Jb"), "a\\x1b[2Jb");
  EXPECT_EQ(echoed_token(std::string("\0\xff", 2)), "\\x00\\xff");
  EXPECT_EQ(echoed_token("plain 1.5 deg"), "plain 1.5 deg");
}

}  // namespace
}  // namespace pheagle
