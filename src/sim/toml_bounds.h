#pragma once
// What may reach toml++: the parser recurses once per dotted-key part and
// per nested array or inline table, so a key of 50,000 parts overflows the
// stack. Every TOML text the program parses (scenario, include, subsystem,
// calibration, catalog, scenery, a --set value) is scanned first and refused
// beyond these limits, naming the line and column where the limit is
// passed. The scan is linear, one pass, and knows TOML's four string forms
// and comments, so dots and brackets inside strings do not count.
#include <cstddef>
#include <string>
#include <string_view>

namespace pheagle {

inline constexpr std::size_t kMaxTomlKeyParts = 32;     // a.b.c... in one key or [table] header
inline constexpr std::size_t kMaxTomlKeyChars = 256;    // one key, bare or quoted, dots included
inline constexpr std::size_t kMaxTomlNesting = 32;      // arrays and inline tables inside each other
inline constexpr std::size_t kMaxTomlLineChars = 65536;  // one line

// Throws InputError (origin:line:col) when `text` passes a limit.
void check_toml_bounds(std::string_view text, const std::string& origin);

}  // namespace pheagle
