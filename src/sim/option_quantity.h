#pragma once
// Command-line options with units: `--amplitude "1 deg"`, `--w1 "2 Hz"`,
// `--duration "1 min"`. A bare number is in the option's own unit (the one
// its help names); a unit of another dimension is an InputError naming the
// option, what it expected and what it found.
#include <string_view>

namespace pheagle {

// option: "--amplitude" (for the message); unit: the internal unit the value
// is returned in ("rad", "rad/s", "s", "1").
double parse_option_quantity(std::string_view text, std::string_view unit, std::string_view option);

}  // namespace pheagle
