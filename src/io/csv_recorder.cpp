#include "io/csv_recorder.h"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>

#include "sim/input_error.h"

namespace pheagle {

namespace {
constexpr size_t kBufferBytes = 1 << 18;
constexpr size_t kMaxNumberChars = 32;  // "-1.2345678901234567e-308" fits

// The coarse clock costs a few ns (vDSO, no syscall) and ticks every few ms:
// plenty to time a flush period of a tenth of a second or more, cheap
// enough to read on every row.
std::int64_t coarse_monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC_COARSE, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace

CsvRecorder::CsvRecorder(const std::filesystem::path& file, std::vector<RecordedSignal> signals,
                         int every_steps, double flush_period_s)
    : path_(file),
      signals_(std::move(signals)),
      every_(every_steps < 1 ? 1 : every_steps),
      flush_period_ns_(static_cast<std::int64_t>(std::llround(std::clamp(flush_period_s, 1e-3, 3600.0) * 1e9))) {
  if (file.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
  }
  file_ = std::make_unique<RowFile>(file);
  last_flush_ns_ = coarse_monotonic_ns();
  size_t width = 1;
  for (const auto& s : signals_) {
    width += static_cast<size_t>(s.signal.size);
    signals_needed_ = std::max(signals_needed_, static_cast<size_t>(s.signal.offset + s.signal.size));
  }
  buffer_.resize(std::max(kBufferBytes, 4 * width * kMaxNumberChars));
  write_header();
}

CsvRecorder::~CsvRecorder() { close(); }

void CsvRecorder::write_header() {
  std::string h = "time_s";
  for (const auto& s : signals_) {
    if (s.signal.size == 1) {
      h += "," + s.column;
    } else {
      for (int i = 0; i < s.signal.size; ++i) h += "," + s.column + "[" + std::to_string(i) + "]";
    }
  }
  h += "\n";
  file_->write_rows(h.data(), h.size(), 0);
}

void CsvRecorder::sample(long step_index, double t_s, std::span<const double> signals) {
  if (step_index % every_ == 0) write_row(t_s, signals);
}

void CsvRecorder::write_row(double t_s, std::span<const double> signals) {
  if (closed_ || !file_->ok()) return;
  PHEAGLE_ASSERT(signals.size() >= signals_needed_);  // a context of the columns' diagram
  size_t width = (1 + signals_.size()) * kMaxNumberChars;
  for (const auto& s : signals_) width += static_cast<size_t>(s.signal.size) * kMaxNumberChars;
  if (used_ + width > buffer_.size()) flush();
  char* p = buffer_.data() + used_;
  char* end = buffer_.data() + buffer_.size();
  p = std::to_chars(p, end, t_s).ptr;
  for (const auto& s : signals_) {
    const double* v = signals.data() + s.signal.offset;
    for (int i = 0; i < s.signal.size; ++i) {
      *p++ = ',';
      p = std::to_chars(p, end, v[i]).ptr;
    }
  }
  *p++ = '\n';
  used_ = static_cast<size_t>(p - buffer_.data());
  ++rows_;
  ++buffered_rows_;
  flush_if_due();
}

void CsvRecorder::flush_if_due() {
  const std::int64_t now = coarse_monotonic_ns();
  if (now - last_flush_ns_ < flush_period_ns_) return;
  flush();
  last_flush_ns_ = now;
}

void CsvRecorder::flush() {
  if (closed_) return;
  if (used_) file_->write_rows(buffer_.data(), used_, buffered_rows_);
  used_ = 0;
  buffered_rows_ = 0;
}

bool CsvRecorder::close() {
  if (closed_) return file_->ok();
  flush();
  closed_ = true;
  return file_->close();
}

long CsvRecorder::rows() const { return closed_ || !file_->ok() ? file_->rows_on_disk() : rows_; }
bool CsvRecorder::ok() const { return file_->ok(); }
const std::string& CsvRecorder::error() const { return file_->error(); }

}  // namespace pheagle
