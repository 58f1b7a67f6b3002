#pragma once
// The lines of a text file (a recording), for tests that count and read rows.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace pheagle::testing {

inline std::vector<std::string> lines_of(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(f, l);) out.push_back(l);
  return out;
}

}  // namespace pheagle::testing
