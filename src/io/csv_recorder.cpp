#include "io/csv_recorder.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>

#include "sim/input_error.h"

namespace pheagle {

namespace {
constexpr size_t kBufferBytes = 1 << 18;
constexpr size_t kMaxNumberChars = 32;  // "-1.2345678901234567e-308" fits
}  // namespace

CsvRecorder::CsvRecorder(const std::filesystem::path& file, std::vector<RecordedSignal> signals,
                         int every_steps)
    : path_(file), signals_(std::move(signals)), every_(every_steps < 1 ? 1 : every_steps) {
  if (file.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
  }
  file_ = std::fopen(file.string().c_str(), "wb");
  if (!file_)
    throw InputError(SourcePlace{file.string(), 0, 0}, "recording", "a file that can be written",
                     std::strerror(errno));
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
  std::fwrite(h.data(), 1, h.size(), file_);
}

void CsvRecorder::sample(long step_index, double t_s, std::span<const double> signals) {
  if (step_index % every_ == 0) write_row(t_s, signals);
}

void CsvRecorder::write_row(double t_s, std::span<const double> signals) {
  if (!file_) return;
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
}

void CsvRecorder::flush() {
  if (!file_) return;
  if (used_) std::fwrite(buffer_.data(), 1, used_, file_);
  used_ = 0;
  std::fflush(file_);
}

void CsvRecorder::close() {
  if (!file_) return;
  flush();
  std::fclose(file_);
  file_ = nullptr;
}

}  // namespace pheagle
