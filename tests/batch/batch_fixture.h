#pragma once
// Files for the batch tests: a fresh folder per test, and a scenario whose
// outputs have a closed form (a unit step through a first-order lag).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pheagle::testing {

inline std::filesystem::path batch_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("pheagle_batch_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::filesystem::path write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// y' = (k u - y) / tau, y(0) = 0, u a step of `amplitude` at t = 1 s; 5 s.
// y(t) = k A (1 - exp(-(t - 1) / tau)) for t >= 1.
inline constexpr const char* kLagScenario = R"(title = "a step through a first-order lag"
[sim]
dt_s = 0.01
duration_s = 5
solver = "rk4"

[inputs]
u = { type = "step", at_s = 1, amplitude = 2, unit = "1" }

[blocks.lag]
type = "low_pass"
tau_s = 0.5
unit = "1"
inputs = { u = "u.y" }

[record]
signals = ["u.y", "lag.y"]
)";

}  // namespace pheagle::testing
