#include "cli/data_file_option.h"

#include <filesystem>

#include "sim/data_dir.h"
#include "sim/input_error.h"

namespace pheagle::cli {

CLI::Validator data_file(const std::string& subdir, const std::string& what) {
  return CLI::Validator(
      [subdir, what](std::string& value) -> std::string {
        if (subdir.empty()) {
          std::error_code ec;
          if (std::filesystem::is_regular_file(value, ec)) return "";
          return what + " '" + value + "' not found (looked for '" +
                 std::filesystem::absolute(value, ec).string() + "')";
        }
        try {
          value = resolve_data_file(value, subdir, what).string();
          return "";
        } catch (const InputError& e) {
          return e.what();
        }
      },
      "FILE", what);
}

std::string version_text() {
  const DataDir d = find_data_dir();
  return std::string("pheagle ") + PHEAGLE_VERSION + "\ndata folder: " + d.path.string() + " (" + d.source + ")";
}

}  // namespace pheagle::cli
