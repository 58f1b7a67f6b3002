#pragma once
// Where a run may write: everything stays inside its output folder.
#include <filesystem>
#include <string>

namespace pheagle {

// True for a non-empty relative path with no ".." part (and no root name):
// joined to the output folder, it names a file inside it. "run.csv" and
// "logs/a.csv" are confined; "/etc/x", "../x", "a/../../x" are not.
bool is_confined_relative_path(const std::string& path);

// Creates `dir` (and parents) for a run's outputs. InputError naming `dir`
// and the option it came from (e.g. "--out") when it cannot be made or is
// not a directory, instead of a bare "filesystem error".
void prepare_output_folder(const std::filesystem::path& dir, const std::string& option);

}  // namespace pheagle
