#include "analysis/sweep.h"

#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "sim/input_error.h"

namespace pheagle::analysis {
namespace {

double phase_rad(const SweepDefinition& s, double t) {
  if (s.shape == SweepShape::Linear) {
    return s.w0_radps * t + (s.w1_radps - s.w0_radps) * t * t / (2.0 * s.duration_s);
  }
  const double ratio = s.w1_radps / s.w0_radps;
  return s.w0_radps * s.duration_s / std::log(ratio) * (std::pow(ratio, t / s.duration_s) - 1.0);
}

}  // namespace

void SweepDefinition::validate() const {
  auto bad = [](const char* what, const char* expected, double found) {
    throw InputError(SourcePlace{}, what, expected, fmt::format("{}", found));
  };
  if (!(w0_radps > 0.0)) bad("sweep start frequency w0 rad/s", "a positive number", w0_radps);
  if (!(w1_radps > w0_radps)) bad("sweep end frequency w1 rad/s", "more than w0", w1_radps);
  if (!(duration_s > 0.0) || !std::isfinite(duration_s)) {
    bad("sweep duration s", "a positive number", duration_s);
  }
  if (!(dt_s > 0.0) || dt_s > duration_s) bad("sweep sample interval dt s", "0 < dt <= duration", dt_s);
  if (w1_radps >= std::numbers::pi / dt_s) {
    throw InputError(SourcePlace{}, "sweep end frequency w1 rad/s",
                     fmt::format("below the Nyquist frequency pi/dt = {:.6g} rad/s",
                                 std::numbers::pi / dt_s),
                     fmt::format("{}", w1_radps));
  }
  if (!std::isfinite(amplitude)) bad("sweep amplitude", "a finite number", amplitude);
  // The sample count must be an index: 1e8 samples is 800 MB per signal.
  if (!((lead_in_s + duration_s + lead_out_s) / dt_s <= 1e8))
    bad("sweep length / dt", "at most 1e8 samples", (lead_in_s + duration_s + lead_out_s) / dt_s);
  if (!(lead_in_s >= 0.0)) bad("sweep lead-in s", "0 or more", lead_in_s);
  if (!(lead_out_s >= 0.0)) bad("sweep lead-out s", "0 or more", lead_out_s);
}

std::size_t SweepDefinition::sample_count() const {
  return static_cast<std::size_t>(std::floor((lead_in_s + duration_s + lead_out_s) / dt_s + 1e-9)) + 1;
}

SweepShape parse_sweep_shape(std::string_view text) {
  if (text == "linear" || text == "lin") return SweepShape::Linear;
  if (text == "log" || text == "logarithmic") return SweepShape::Logarithmic;
  throw InputError(SourcePlace{}, "sweep shape", "linear or log", std::string(text));
}

std::optional<double> default_sweep_amplitude(std::string_view control, bool input_is_angle) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  if (control == "elevator") return 1.0 * kDeg;
  if (control == "aileron" || control == "rudder") return 2.0 * kDeg;
  if (control == "throttle") return 0.05;
  if (input_is_angle) return 1.0 * kDeg;
  return std::nullopt;
}

double sweep_frequency_radps(const SweepDefinition& s, double t) {
  if (s.shape == SweepShape::Linear) return s.w0_radps + (s.w1_radps - s.w0_radps) * t / s.duration_s;
  return s.w0_radps * std::pow(s.w1_radps / s.w0_radps, t / s.duration_s);
}

std::vector<double> sweep_samples(const SweepDefinition& s) {
  s.validate();
  std::vector<double> u(s.sample_count());
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double t = static_cast<double>(k) * s.dt_s - s.lead_in_s;
    u[k] = (t < 0.0 || t > s.duration_s + 1e-9) ? 0.0 : s.amplitude * std::sin(phase_rad(s, t));
  }
  return u;
}

}  // namespace pheagle::analysis
