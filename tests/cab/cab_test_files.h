#pragma once
// Files the cab tests write: a temporary folder removed on exit, and a CSV
// of A/D channel voltages in the replay format (time_s, ad0_V .. ad15_V).
#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace pheagle::cab::test {

struct TempDir {
  explicit TempDir(const std::string& name)
      : path(std::filesystem::temp_directory_path() / ("pheagle_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::filesystem::path path;
};

// Row r at time r seconds: volts(r, channel).
template <class Volts>
std::filesystem::path write_ad_csv(const std::filesystem::path& file, int rows, Volts volts) {
  std::ofstream f(file);
  f << "time_s";
  for (int c = 0; c < 16; ++c) f << ",ad" << c << "_V";
  f << "\n";
  for (int r = 0; r < rows; ++r) {
    f << r;
    for (int c = 0; c < 16; ++c) f << "," << volts(r, c);
    f << "\n";
  }
  return file;
}

}  // namespace pheagle::cab::test
