#include "sim/run_limits.h"

#include <cmath>
#include <system_error>

#include <fmt/format.h>

#include "sim/input_error.h"

namespace pheagle {

StepCount step_count(double duration_s, double dt_s) {
  StepCount c;
  const double n = std::round(duration_s / dt_s);
  if (!(n <= kMaxRunSteps)) {
    c.problem = fmt::format("at most {:g} steps (duration_s / dt_s); {:g} s at dt_s = {:g} s is {:.3g} steps",
                            kMaxRunSteps, duration_s, dt_s, duration_s / dt_s);
    return c;
  }
  c.steps = static_cast<std::int64_t>(n);
  return c;
}

std::uintmax_t estimated_csv_bytes(std::int64_t rows, int columns) {
  constexpr std::uintmax_t kCellBytes = 25;  // "-1.2345678901234567e-308" and a separator
  return static_cast<std::uintmax_t>(rows < 0 ? 0 : rows) * static_cast<std::uintmax_t>(columns + 1) * kCellBytes;
}

void check_recording_fits(const std::filesystem::path& file, std::uintmax_t bytes) {
  std::error_code ec;
  const auto dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  const std::filesystem::space_info s = std::filesystem::space(dir, ec);
  if (ec) return;  // nothing to compare with: the checked writes still catch a full disk
  if (bytes > s.available)
    throw InputError(SourcePlace{file.string(), 0, 0}, "recording",
                     fmt::format("a recording that fits the {:.3g} MB free there", static_cast<double>(s.available) / 1e6),
                     fmt::format("up to {:.3g} MB (record.rate_hz or sim.dt_s, duration_s make it smaller)",
                                 static_cast<double>(bytes) / 1e6));
}

}  // namespace pheagle
