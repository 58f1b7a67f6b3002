#pragma once
// What a run may ask for before it starts (issue 12, item 8): a step count
// that fits (duration_s = 1e300 overflowed it and ran 0 steps; dt_s = 1e-9
// started a billion steps), and a recording that fits the disk it goes to
// (250 GB of CSV started without a word).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace pheagle {

inline constexpr double kMaxRunSteps = 1e9;  // about 3 hours at 10 us per step: beyond, not meant

// The number of steps of duration_s at dt_s, or why it is refused.
struct StepCount {
  std::int64_t steps = 0;
  std::string problem;  // "" = fine
};
StepCount step_count(double duration_s, double dt_s);

// An estimate of a recording's size: rows x (columns x the longest number
// std::to_chars writes for a double, 24 characters, plus a comma).
std::uintmax_t estimated_csv_bytes(std::int64_t rows, int columns);

// Refuses (InputError naming `file` and the sizes) a recording that would not
// fit in the space available where `file` goes; the caller names the key.
void check_recording_fits(const std::filesystem::path& file, std::uintmax_t bytes);

}  // namespace pheagle
