#pragma once
// Bad input (a file, a scenario key, a command-line value) as opposed to a bug.
// Bugs are caught with PHEAGLE_ASSERT; bad input throws InputError, always at
// load time, never inside the step. The message names where (file:line:col),
// what was expected and what was found, so a student can fix the file alone.
#include <stdexcept>
#include <cstddef>
#include <string>
#include <string_view>

namespace pheagle {

struct SourcePlace {
  std::string file;  // empty when the input did not come from a file
  int line = 0;      // 1-based; 0 = unknown
  int column = 0;    // 1-based; 0 = unknown
  std::string str() const;  // "file:line:col" (parts that are known)
};

// What an error shows of a value it found: at most kMaxEchoedChars
// characters, control and non-ASCII bytes escaped, the total length said
// when cut. Every InputError's `found` passes through it.
inline constexpr std::size_t kMaxEchoedChars = 80;
std::string echoed_token(std::string_view found);

class InputError : public std::runtime_error {
 public:
  // what: what the value means (e.g. "wing area S ft^2 (entry 5)")
  // expected / found: e.g. "a positive number", "-184"
  InputError(SourcePlace where, const std::string& what, const std::string& expected,
             const std::string& found);
  // A free-form message with a place.
  InputError(SourcePlace where, const std::string& message);

  const SourcePlace& where() const { return where_; }

 private:
  SourcePlace where_;
};

}  // namespace pheagle

// Bugs: always armed, also in release builds (a broken invariant must never fly on).
#define PHEAGLE_ASSERT(cond)                                                     \
  do {                                                                           \
    if (!(cond)) ::pheagle::assertion_failed(#cond, __FILE__, __LINE__);         \
  } while (0)

namespace pheagle {
[[noreturn]] void assertion_failed(const char* cond, const char* file, int line);
}
