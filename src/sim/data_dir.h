#pragma once
// Where the shipped aircraft, scenery and scenarios are, from any working
// directory: the first of
//   1. $PHEAGLE_DATA_DIR (a lab's own copy),
//   2. <executable>/../share/pheagle (what `cmake --install` and the .deb lay out),
//   3. the source tree the binary was built from (a developer's checkout).
// `pheagle --version` prints the one in use and why.
#include <filesystem>
#include <string>
#include <string_view>

namespace pheagle {

struct DataDir {
  std::filesystem::path path;
  std::string source;  // "PHEAGLE_DATA_DIR", "installed", "source tree"
};

DataDir find_data_dir();

// A file named on the command line (`pheagle run navion_elevator_step.toml`):
// as given (relative to the working directory), else <data>/<subdir>/<given>.
// Missing in both: an InputError naming the file, what it is and every place
// looked in.
std::filesystem::path resolve_data_file(const std::string& given, std::string_view subdir, std::string_view what);

}  // namespace pheagle
