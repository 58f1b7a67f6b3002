#include "sim/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/format.h>

namespace pheagle {

namespace {

std::string kind_of(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

// Closes the descriptor on every path out, the throwing ones included.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string read_input_file(const std::filesystem::path& path, const std::string& what, std::size_t max_bytes,
                            const SourcePlace& named_at) {
  const std::string name = path.string();
  // The place the error points at: the file itself; where it was named
  // goes in the text, so both are in the message.
  const std::string named = named_at.file.empty() ? "" : " (named at " + named_at.str() + ")";
  auto refuse = [&](const std::string& found) {
    throw InputError(SourcePlace{name, 0, 0}, what + named, "a readable file", found);
  };
  const Fd f{::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (f.fd < 0) refuse(std::string("cannot open it: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) refuse(std::string("it cannot be examined: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) refuse(kind_of(st.st_mode));
  if (static_cast<unsigned long long>(st.st_size) > max_bytes)
    refuse(fmt::format("{} bytes, more than the limit of {} bytes for a {}", st.st_size, max_bytes, what));
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < text.size()) {
    const ssize_t n = ::read(f.fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) refuse(std::string("reading it failed: ") + std::strerror(errno));
    if (n == 0) break;  // shrank while read: what is there is the file
    got += static_cast<std::size_t>(n);
  }
  text.resize(got);
  return text;
}

}  // namespace pheagle
