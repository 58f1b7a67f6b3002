// The instructor's token file (net/instructor_server.h): the operator
// creates it (e.g. `head -c 24 /dev/urandom | base64 > ~/.config/pheagle/instructor.token;
// chmod 600 ...`) on the sim machine and copies it to the instructor's.
#include <sys/stat.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <fstream>
#include <sstream>

#include "net/instructor_server.h"
#include "sim/input_error.h"

namespace pheagle::net {

std::string read_instructor_token(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourcePlace{file.string()}, "instructor token file", "a readable file holding the token", "cannot open it");
  std::ostringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!t.empty() && space(t.back())) t.pop_back();
  std::size_t first = 0;
  while (first < t.size() && space(t[first])) ++first;
  t.erase(0, first);
  if (t.empty()) throw InputError(SourcePlace{file.string()}, "instructor token file", "a token (one line of text)", "an empty file");
  if (t.find('\n') != std::string::npos)
    throw InputError(SourcePlace{file.string(), 2}, "instructor token file", "the token on one line", "more than one line");
  struct stat st {};
  if (::stat(file.c_str(), &st) == 0 && (st.st_mode & (S_IRWXG | S_IRWXO)) != 0)
    spdlog::warn("instructor token file {} may be read by other users (chmod 600 it)", file.string());
  return t;
}

}  // namespace pheagle::net
