// The recording does not lie (issue 12, item 7): rows reach the kernel on a
// wall-clock period while the run goes on, every write and the close are
// checked, and after an I/O error the file holds exactly the rows reported,
// none torn. Before the fix /dev/full "recorded" every row and exited 0.
#include <signal.h>
#include <sys/resource.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "io/csv_recorder.h"
#include "support/text_lines.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;

using testing::lines_of;

fs::path temp_file(const std::string& name) {
  const auto d = fs::temp_directory_path() / "pheagle_rec_durability";
  fs::create_directories(d);
  fs::remove(d / name);
  return d / name;
}

TEST(CsvRecorderDurability, RowsReachTheFileWithinTheFlushPeriodWhileRecording) {
  const auto path = temp_file("period.csv");
  double x[1] = {0};
  CsvRecorder rec(path, {{"x_ft", SignalSlot{0, 1, "ft", "b.x_ft"}}}, 1, 0.05);
  rec.sample(0, 0.0, x);
  rec.sample(1, 0.01, x);
  // Within the period the rows wait in the buffer (that is what keeps
  // recording cheap): only the header is in the file.
  EXPECT_EQ(lines_of(path).size(), 1u);
  std::this_thread::sleep_for(std::chrono::milliseconds(120));
  rec.sample(2, 0.02, x);  // the first row after the period hands the buffer over
  const auto lines = lines_of(path);  // read by another stream: what a SIGKILL would leave
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[3], "0.02,0");
}

TEST(CsvRecorderDurability, DevFullFailsWithTheErrorAndNoRows) {
  double x[1] = {1};
  CsvRecorder rec("/dev/full", {{"x_ft", SignalSlot{0, 1, "ft", "b.x_ft"}}}, 1);
  for (int k = 0; k < 10; ++k) rec.sample(k, k * 0.01, x);
  EXPECT_FALSE(rec.close());
  EXPECT_FALSE(rec.ok());
  EXPECT_NE(rec.error().find("No space left on device"), std::string::npos) << rec.error();
  EXPECT_EQ(rec.rows(), 0);
}

// A disk that fills mid-run, made with RLIMIT_FSIZE: write(2) fails with
// EFBIG once the file would pass the limit, as on a full disk.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &old_);
    old_handler_ = signal(SIGXFSZ, SIG_IGN);
    rlimit lim = old_;
    lim.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &lim);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  sighandler_t old_handler_;
};

TEST(CsvRecorderDurability, AFullDiskKeepsOnlyWholeRowsAndReportsTheirCount) {
  const auto path = temp_file("full.csv");
  double x[2] = {0, 0};
  CsvRecorder rec(path, {{"x_ft", SignalSlot{0, 1, "ft", "b.x_ft"}}, {"y_ft", SignalSlot{1, 1, "ft", "b.y_ft"}}}, 1);
  long sampled = 0;
  {
    const FileSizeLimit limit(300000);  // more than one 256 KiB buffer, so one block lands in part
    for (int k = 0; k < 100000; ++k) {
      x[0] = k * 1.0 / 3.0;
      x[1] = -k * 7.0;
      rec.sample(k, k * 0.01, x);
      ++sampled;
    }
    EXPECT_FALSE(rec.close());
  }
  EXPECT_FALSE(rec.ok());
  EXPECT_NE(rec.error().find("File too large"), std::string::npos) << rec.error();
  const auto lines = lines_of(path);
  ASSERT_GT(lines.size(), 1000u);
  EXPECT_LT(static_cast<long>(lines.size()) - 1, sampled);
  EXPECT_EQ(static_cast<long>(lines.size()) - 1, rec.rows());  // the count is the truth
  EXPECT_LE(fs::file_size(path), 300000u);
  for (const auto& l : lines) EXPECT_EQ(std::count(l.begin(), l.end(), ','), 2) << l;  // none torn
  std::ifstream f(path, std::ios::binary);
  f.seekg(-1, std::ios::end);
  EXPECT_EQ(f.get(), '\n');
}

}  // namespace
}  // namespace pheagle
