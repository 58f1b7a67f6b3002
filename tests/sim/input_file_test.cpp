// Input paths that are not files (issue 12, item 5): /dev/zero was read until
// memory ran out, a FIFO hung forever, a directory read as empty. Each is
// refused at once, naming the path and what it is.
#include "sim/input_file.h"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "support/input_error_text.h"

#include <chrono>
#include <filesystem>
#include <fstream>

#include "sim/config.h"
#include "fdm/sad_file.h"
#include "sources/csv_series.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const auto d = fs::temp_directory_path() / "pheagle_input_file_test";
  fs::create_directories(d);
  return d;
}

std::string error_of(const std::function<void()>& f) { return testing::input_error_text(f); }

TEST(InputFile, ARegularFileIsReadWhole) {
  const auto p = temp_dir() / "ok.txt";
  std::ofstream(p) << "line 1\nline 2\n";
  EXPECT_EQ(read_input_file(p, "test file", 100), "line 1\nline 2\n");
}

TEST(InputFile, DevZeroIsRefusedAsADevice) {
  const std::string e = error_of([] { read_input_file("/dev/zero", "SAD file", kMaxSadInputBytes); });
  EXPECT_NE(e.find("/dev/zero"), std::string::npos) << e;
  EXPECT_NE(e.find("a character device"), std::string::npos) << e;
}

TEST(InputFile, AFifoIsRefusedAtOnceInsteadOfBlocking) {
  const auto p = temp_dir() / "fifo";
  fs::remove(p);
  ASSERT_EQ(mkfifo(p.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of([&] { read_input_file(p, "scenario", kMaxTomlInputBytes); });
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(s, 1.0);
  EXPECT_NE(e.find("a FIFO"), std::string::npos) << e;
  fs::remove(p);
}

TEST(InputFile, ADirectoryIsRefusedByName) {
  const auto d = temp_dir();
  const std::string e = error_of([&] { Config::load_file(d); });
  EXPECT_NE(e.find(d.string()), std::string::npos) << e;
  EXPECT_NE(e.find("a directory"), std::string::npos) << e;
}

TEST(InputFile, AFileOverTheLimitIsRefusedWithItsSize) {
  const auto p = temp_dir() / "big.sad";
  std::ofstream(p) << std::string(kMaxSadInputBytes + 1, '1');
  const std::string e = error_of([&] { load_sad_file(p); });
  EXPECT_NE(e.find(std::to_string(kMaxSadInputBytes + 1) + " bytes"), std::string::npos) << e;
}

TEST(InputFile, AMissingFileSaysSo) {
  const std::string e = error_of([] { read_input_file("/no/such/file.toml", "scenario", 10); });
  EXPECT_NE(e.find("/no/such/file.toml"), std::string::npos) << e;
  EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
}

TEST(InputFile, WhereThePathWasNamedIsInTheMessage) {
  const std::string e = error_of([] { read_input_file("/dev/null", "SAD file", 10, SourcePlace{"a.toml", 4, 7}); });
  EXPECT_NE(e.find("named at a.toml:4:7"), std::string::npos) << e;
}

TEST(InputFile, EveryReaderRefusesDevZero) {
  EXPECT_NE(error_of([] { load_sad_file("/dev/zero"); }).find("character device"), std::string::npos);
  EXPECT_NE(error_of([] { Config::load_file("/dev/zero"); }).find("character device"), std::string::npos);
  EXPECT_NE(error_of([] { load_csv_series("/dev/zero", "time_s", "x", ""); }).find("character device"),
            std::string::npos);
}

}  // namespace
}  // namespace pheagle
