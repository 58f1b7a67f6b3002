#include "io/row_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "sim/input_error.h"

namespace pheagle {

RowFile::RowFile(const std::filesystem::path& path) : path_(path.string()) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(SourcePlace{path_, 0, 0}, "recording", "a file that can be written", std::strerror(errno));
  error_.reserve(128);  // fail() then assigns without allocating in the common case
}

RowFile::~RowFile() { close(); }

void RowFile::fail(const char* what, int err) {
  if (!error_.empty()) return;
  error_ = std::string(what) + " " + path_ + ": " + std::strerror(err);
}

bool RowFile::write_rows(const char* data, std::size_t n, long rows) {
  if (fd_ < 0 || !ok()) return false;
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd_, data + done, n - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      // Keep the whole rows that made it; cut the torn one so a reader of
      // the file never sees half a row.
      const int err = w < 0 ? errno : ENOSPC;
      const char* last_nl = nullptr;
      for (const char* p = data; p < data + done; ++p)
        if (*p == '\n') last_nl = p;
      const long whole = static_cast<long>(std::count(data, data + done, '\n'));
      const long long keep = bytes_on_disk_ + (last_nl ? (last_nl - data) + 1 : 0);
      if (::ftruncate(fd_, keep) == 0) {
        bytes_on_disk_ = keep;
        rows_on_disk_ += whole;
      }
      fail("writing", err);
      return false;
    }
    done += static_cast<std::size_t>(w);
  }
  bytes_on_disk_ += static_cast<long long>(n);
  rows_on_disk_ += rows;
  return true;
}

bool RowFile::close() {
  if (fd_ < 0) return ok();
  if (::close(fd_) != 0) fail("closing", errno);
  fd_ = -1;
  return ok();
}

}  // namespace pheagle
