#pragma once
// The frequency-sweep (chirp) definition used by `pheagle sweep`: the thesis's
// automated sweep is 0.2 to 12 rad/s over 60 s sampled every 0.02 s (p. 79).
// The chirp input block that flies it belongs to the block library; this is
// only the definition, its validation and the sampled signal for offline use.
//
//   linear:      w(t) = w0 + (w1 - w0) t / T,   phi(t) = w0 t + (w1 - w0) t^2 / (2 T)
//   logarithmic: w(t) = w0 (w1/w0)^(t/T),       phi(t) = w0 T / ln(w1/w0) ((w1/w0)^(t/T) - 1)
//   u(t) = amplitude sin(phi(t))
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace pheagle::analysis {

enum class SweepShape { Linear, Logarithmic };

struct SweepDefinition {
  double w0_radps = 0.2;
  double w1_radps = 12.0;
  double duration_s = 60.0;
  double dt_s = 0.02;
  double amplitude = 1.0;  // in the control's internal unit (rad for surfaces; see default_sweep_amplitude)
  SweepShape shape = SweepShape::Linear;
  // Trim (zero input) recorded before and after the sweep itself. The sweep
  // starts at lead_in_s. A lead-out lets the response ring out inside the
  // record, which the spectral estimate of the top of the band needs
  // (CIFER practice: a few seconds of trim at both ends).
  double lead_in_s = 0.0;
  double lead_out_s = 5.0;

  // Throws InputError: w0 > 0, w1 > w0, duration > 0, 0 < dt <= duration,
  // w1 below Nyquist (pi / dt), finite amplitude, lead-in/out >= 0.
  void validate() const;
  // Samples at t = 0, dt, ..., lead_in + duration + lead_out.
  std::size_t sample_count() const;
};

SweepShape parse_sweep_shape(std::string_view text);  // "linear" | "log"

// What `pheagle sweep` flies when no --amplitude is given, in the control's
// internal unit. A sweep identifies the small-perturbation model, so a surface
// moves about a degree: 1 deg of elevator (pitch responds strongly: a Navion's
// q peaks near 4 deg/s at the short period), 2 deg of aileron or rudder (their
// rate responses per degree are weaker, and a cleaner coherence needs the
// larger signal), 5 % of throttle. An [inputs] entry in an angle unit gets
// 1 deg; any other free input has no sensible default (nullopt: ask for one).
std::optional<double> default_sweep_amplitude(std::string_view control, bool input_is_angle);

// Instantaneous frequency (t_s from the start of the sweep itself) and the
// sampled signal u(k dt) including lead-in and lead-out.
double sweep_frequency_radps(const SweepDefinition& sweep, double t_s);
std::vector<double> sweep_samples(const SweepDefinition& sweep);

}  // namespace pheagle::analysis
