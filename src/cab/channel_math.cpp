#include "cab/channel_math.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pheagle::cab {

double thesis_smoothing_cutoff_Hz() {
  const double tau_s = (1.0 / thesis_smoothing_rate_Hz) / std::log(1.0 / thesis_smoothing_previous_weight);
  return 1.0 / (2.0 * std::numbers::pi * tau_s);
}

double smoothing_alpha(double cutoff_Hz, double dt_s) {
  if (cutoff_Hz <= 0.0) return 1.0;
  return 1.0 - std::exp(-2.0 * std::numbers::pi * cutoff_Hz * dt_s);
}

double ad_normalized(double volts_V, const AdCalibration& cal) {
  double n = volts_V >= cal.centre_V ? (volts_V - cal.centre_V) / (cal.high_V - cal.centre_V)
                                     : (volts_V - cal.centre_V) / (cal.centre_V - cal.low_V);
  const double magnitude = std::abs(n);
  n = magnitude <= cal.dead_band ? 0.0 : std::copysign((magnitude - cal.dead_band) / (1.0 - cal.dead_band), n);
  return std::clamp(n, -1.0, 1.0);
}

double ad_value(double volts_V, const AdChannel& ch) {
  const double n = ch.negate ? -ad_normalized(volts_V, ch.calibration) : ad_normalized(volts_V, ch.calibration);
  return 0.5 * (ch.min + ch.max) + 0.5 * n * (ch.max - ch.min);
}

namespace {
double scaled(double x, GaugeScale scale) {
  return scale == GaugeScale::linear ? x : std::copysign(std::sqrt(std::abs(x)), x);
}
}  // namespace

double gauge_fraction(double value, const DaChannel& ch) {
  const double v = scaled(ch.negate ? -value : value, ch.scale);
  const double lo = scaled(ch.min, ch.scale);
  const double hi = scaled(ch.max, ch.scale);
  const double f = (v - lo) / (hi - lo);
  return ch.clamp ? std::clamp(f, 0.0, 1.0) : f;
}

double gauge_volts(double value, const DaChannel& ch) {
  return ch.volts_min_V + gauge_fraction(value, ch) * (ch.volts_max_V - ch.volts_min_V);
}

}  // namespace pheagle::cab
