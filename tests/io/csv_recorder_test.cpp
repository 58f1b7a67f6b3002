// The CSV recorder: header with units, exact round-trip of values, rate,
// and that what was sampled is on disk after close.
#include "io/csv_recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace pheagle {
namespace {

std::vector<std::string> read_lines(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);) lines.push_back(l);
  return lines;
}

TEST(CsvRecorder, WritesHeaderAndRowsThatReadBackExactly) {
  const auto path = std::filesystem::temp_directory_path() / "pheagle_rec_test" / "run.csv";
  // A context's signals: a.alt_ft at offset 0, a.quat at 1..4.
  double signals[5] = {0, 1, 0, 0, 0};
  double* alt = signals;
  double* quat = signals + 1;
  {
    CsvRecorder rec(path, {{"alt_ft", SignalSlot{0, 1, "ft", "a.alt_ft"}}, {"quat", SignalSlot{1, 4, "", "a.quat"}}}, 1);
    for (int k = 0; k < 5; ++k) {
      alt[0] = 1000.0 / 3.0 * k;  // not exactly representable in short decimals
      quat[1] = std::sqrt(2.0) * k;
      rec.sample(k, 0.01 * k, signals);
    }
    EXPECT_EQ(rec.rows(), 5);
  }  // destructor closes
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(lines[0], "time_s,alt_ft,quat[0],quat[1],quat[2],quat[3]");
  std::stringstream row(lines[4]);
  std::string cell;
  std::vector<double> v;
  while (std::getline(row, cell, ',')) v.push_back(std::strtod(cell.c_str(), nullptr));
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0], 0.01 * 3);
  EXPECT_EQ(v[1], 1000.0 / 3.0 * 3);  // bit-exact round trip
  EXPECT_EQ(v[3], std::sqrt(2.0) * 3);
}

TEST(CsvRecorder, RecordsEveryNthStep) {
  const auto path = std::filesystem::temp_directory_path() / "pheagle_rec_test" / "every.csv";
  double x[1] = {0};
  {
    CsvRecorder rec(path, {{"x", SignalSlot{0, 1, "", "b.x"}}}, 10);
    for (int k = 0; k < 100; ++k) rec.sample(k, k * 0.01, x);
    rec.close();
    EXPECT_EQ(rec.rows(), 10);
  }
  EXPECT_EQ(read_lines(path).size(), 11u);
}

TEST(CsvRecorder, LargeRunsSpillTheBufferWithoutLosingRows) {
  const auto path = std::filesystem::temp_directory_path() / "pheagle_rec_test" / "big.csv";
  double x[1] = {0};
  CsvRecorder rec(path, {{"x", SignalSlot{0, 1, "", "b.x"}}}, 1);
  for (int k = 0; k < 100000; ++k) {
    x[0] = k;
    rec.sample(k, k, x);
  }
  rec.close();
  const auto lines = read_lines(path);
  ASSERT_EQ(lines.size(), 100001u);
  EXPECT_EQ(lines.back(), "99999,99999");
}

TEST(CsvRecorder, UnwritablePathIsABadInputError) {
  EXPECT_THROW(CsvRecorder("/proc/pheagle/run.csv", {{"x", SignalSlot{0, 1, "", "b.x"}}}, 1), InputError);
}

}  // namespace
}  // namespace pheagle
