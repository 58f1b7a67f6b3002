#include "app/sad_scenario.h"

#include <algorithm>
#include <cctype>

#include <fmt/format.h>

namespace pheagle {

bool is_sad_file(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".sad";
}

std::string sad_scenario_text(const std::filesystem::path& sad_path) {
  const std::filesystem::path abs = std::filesystem::absolute(sad_path);
  // A TOML literal string: the path as written, no escapes needed.
  return fmt::format(
      "title = \"{0}: the 6-DOF at its SAD trim point\"\n"
      "[sim]\ndt_s = 0.01\nduration_s = 30\nsolver = \"rk4\"\n"
      "[aircraft]\nsad = '{1}'\n"
      "[trim]\n",
      abs.filename().string(), abs.string());
}

}  // namespace pheagle
