#pragma once
// Command-line file arguments that say what they looked for: a scenario named
// on the command line is found as given or among the shipped ones (the data
// folder, sim/data_dir.h), and a missing file is reported with its name, what
// it is and every place looked in (CLI11's bare "File does not exist" was not).
#include <string>

#include <CLI/CLI.hpp>

namespace pheagle::cli {

// subdir: the data folder's subfolder to try ("scenarios"), or "" for files
// that are never shipped (a recorded run.csv). what: "scenario file".
CLI::Validator data_file(const std::string& subdir, const std::string& what);

// The --version text: version and the data folder in use.
std::string version_text();

}  // namespace pheagle::cli
