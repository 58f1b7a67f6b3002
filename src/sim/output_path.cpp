#include "sim/output_path.h"

#include <system_error>

#include "sim/input_error.h"

namespace pheagle {

bool is_confined_relative_path(const std::string& path) {
  if (path.empty()) return false;
  const std::filesystem::path p(path);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory()) return false;
  for (const auto& part : p)
    if (part == "..") return false;
  return p.has_filename();
}

void prepare_output_folder(const std::filesystem::path& dir, const std::string& option) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec && std::filesystem::is_directory(dir, ec)) return;
  const std::string why = ec ? ec.message() : "it exists and is not a directory";
  throw InputError(SourcePlace{option, 0, 0}, "output folder '" + dir.string() + "'",
                   "a folder that can be created and written", why);
}

}  // namespace pheagle
