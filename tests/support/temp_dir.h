#pragma once
// A fresh, empty folder under the system's temporary directory, for tests
// that run pheagle and read what it writes ("pheagle_<name>", emptied first).
#include <filesystem>
#include <string>

namespace pheagle::testing {

inline std::filesystem::path empty_temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("pheagle_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace pheagle::testing
