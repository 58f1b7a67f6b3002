#pragma once
// The channel math of the cab, as pure functions (no state, no allocation).
//
// A/D, per channel (AdChannel):
//   volts  = min_V + (max_V - min_V) counts / (2^bits - 1)       (CardSpan)
//   n      = (volts - centre_V) / (high_V - centre_V)   volts >= centre_V
//          = (volts - centre_V) / (centre_V - low_V)    volts <  centre_V
//   n      = 0                               |n| <= dead_band
//          = sign(n) (|n| - db) / (1 - db)   otherwise (no jump at the edge)
//   n      = clamp(n, -1, 1), negated for roll and rudder
//   value  = (min + max) / 2 + n (max - min) / 2
// With the default calibration (centre mid-range, ends at the volts range)
// this is the thesis's linear count-to-range map.
//
// Smoothing: the thesis's new = 0.4 reading + 0.6 previous at 24 Hz is the
// exact discrete form of a first-order lag tau dy/dt = x - y, with
//   alpha = 1 - exp(-dt / tau),  0.6 = exp(-(1/24 s) / tau)
//   tau   = (1/24) / ln(1/0.6) = 0.08157 s,  f_c = 1 / (2 pi tau) = 1.951 Hz.
// Expressed as the cutoff, it means the same filter at any step (alpha =
// 0.1154 at 100 Hz).
//
// D/A, per gauge (DaChannel), s(x) = x (linear) or sign(x) sqrt|x| (the
// vertical speed indicator's square-root scale):
//   f      = (s(v) - s(min)) / (s(max) - s(min)),  v negated first if asked
//   f      = clamp(f, 0, 1) when the gauge clamps (min > max reverses it)
//   volts  = volts_min_V + f (volts_max_V - volts_min_V)
#include "cab/cab_definition.h"

namespace pheagle::cab {

inline constexpr double thesis_smoothing_rate_Hz = 24.0;
inline constexpr double thesis_smoothing_previous_weight = 0.6;

// 1.951 Hz: the cutoff that makes alpha = 0.4 at 24 Hz.
double thesis_smoothing_cutoff_Hz();
// The weight of the new reading for a first-order low pass; 1 when cutoff_Hz is 0.
double smoothing_alpha(double cutoff_Hz, double dt_s);
inline double smooth(double previous, double reading, double alpha) {
  return previous + alpha * (reading - previous);
}

// Calibrated and dead-banded position in [-1, 1] (not negated).
double ad_normalized(double volts_V, const AdCalibration& calibration);
// The engineering value of one A/D reading (calibration, dead band, negation).
double ad_value(double volts_V, const AdChannel& channel);

// The fraction of the gauge's volts span for `value`.
double gauge_fraction(double value, const DaChannel& channel);
double gauge_volts(double value, const DaChannel& channel);

}  // namespace pheagle::cab
