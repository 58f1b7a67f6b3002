#pragma once
// An output file of text rows that never lies about what it holds.
//
// Every write(2) and close(2) is checked; the first failure (a full disk,
// /dev/full, an I/O error) is kept as the file's error and nothing more is
// written. A block that reached the disk only in part is cut back to its last
// whole row (ftruncate), so the file holds exactly rows_on_disk() complete
// rows and no torn one. Bytes handed to write(2) are in the kernel's page
// cache: they survive a SIGKILL of the process (not a power cut: no fsync).
// Used by the CSV recorder; allocation-free after open.
#include <cstddef>
#include <filesystem>
#include <string>

namespace pheagle {

class RowFile {
 public:
  // Creates or truncates `path`; throws InputError naming it when it cannot.
  explicit RowFile(const std::filesystem::path& path);
  ~RowFile();
  RowFile(const RowFile&) = delete;
  RowFile& operator=(const RowFile&) = delete;

  // Writes `n` bytes that end on a row boundary and hold `rows` rows ('\n'
  // ends each). False once any write has failed (then error() says why).
  bool write_rows(const char* data, std::size_t n, long rows);
  // Closes (idempotent); false if the close or any earlier write failed.
  bool close();

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }  // "" while ok
  long rows_on_disk() const { return rows_on_disk_; }

 private:
  void fail(const char* what, int err);
  int fd_ = -1;
  std::string path_;
  std::string error_;
  long long bytes_on_disk_ = 0;
  long rows_on_disk_ = 0;
};

}  // namespace pheagle
