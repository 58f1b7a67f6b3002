#pragma once
// Loading a cab file (aircraft/cab/pheagle2.toml; format in docs/cab.md).
// Strict: an unknown key, a channel used twice, a range with min = max, a
// channel beyond its card or a base address outside 0x000-0x3ff throws
// InputError naming file:line:col, what was expected and what was found.
#include <filesystem>
#include <string>
#include <string_view>

#include "cab/cab_definition.h"

namespace pheagle::cab {

CabDefinition load_cab_file(const std::filesystem::path& path);
CabDefinition parse_cab(std::string_view text, const std::string& origin);

// The shipped cab file (aircraft/cab/pheagle2.toml of the source tree).
std::filesystem::path default_cab_file();

}  // namespace pheagle::cab
