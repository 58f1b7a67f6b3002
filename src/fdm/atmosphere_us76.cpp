#include "fdm/atmosphere_us76.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/finite_cast.h"
#include "sim/input_error.h"

namespace pheagle {

namespace {

constexpr double kRstar = 8314.32;  // J/(kmol K), the 1976 value
constexpr double kM0 = 28.9644;     // kg/kmol, sea-level mean molecular weight
constexpr double kG0 = 9.80665;     // m/s^2 (m'/s^2 per geopotential metre)
constexpr double kR0 = 6356766.0;   // m, effective earth radius of the standard
constexpr double kGamma = 1.4;
constexpr double kGMR = kG0 * kM0 / kRstar;  // K/m', the hydrostatic constant

// Layer bases, geopotential m', and lapse rates, K/m'.
constexpr double kHb[7] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
constexpr double kLb[7] = {-0.0065, 0.0, 0.0010, 0.0028, 0.0, -0.0028, -0.0020};

// M/M0 at 80.0, 80.5, ..., 86.0 km geometric (U.S. Standard Atmosphere 1976, Table 8).
constexpr double kMRatio[13] = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                0.999694, 0.999641, 0.999579};

double layer_pressure(double p_b, double t_b, double lapse, double dh) {
  if (lapse == 0.0) return p_b * std::exp(-kGMR * dh / t_b);
  return p_b * std::pow(t_b / (t_b + lapse * dh), kGMR / lapse);
}

}  // namespace

double geopotential_from_geometric_m(double h_m) { return kR0 * h_m / (kR0 + h_m); }

double us76_molecular_weight_ratio(double h_m) {
  if (std::isnan(h_m)) return h_m;
  if (h_m <= 80000.0) return 1.0;
  const double s = std::min((h_m - 80000.0) / 500.0, 12.0);
  const int i = clamped_int(s, 0, 11, 11);
  const double f = s - i;
  return kMRatio[i] + f * (kMRatio[i + 1] - kMRatio[i]);
}

Us76Atmosphere::Us76Atmosphere(double sea_level_temperature_K, double sea_level_pressure_Pa)
    : t_sl_(sea_level_temperature_K), p_sl_(sea_level_pressure_Pa) {
  PHEAGLE_ASSERT(sea_level_temperature_K > kMinSeaLevelTemperature_K);
  PHEAGLE_ASSERT(sea_level_pressure_Pa > 0);
  t_base_[0] = sea_level_temperature_K;
  p_base_[0] = sea_level_pressure_Pa;
  for (int i = 1; i < kLayers; ++i) {
    const double dh = kHb[i] - kHb[i - 1];
    t_base_[i] = t_base_[i - 1] + kLb[i - 1] * dh;
    p_base_[i] = layer_pressure(p_base_[i - 1], t_base_[i - 1], kLb[i - 1], dh);
  }
}

AtmosphereSample Us76Atmosphere::at_geometric_m(double altitude_m) const {
  // A NaN altitude (a diverged state) has no air: NaN out, so the run's
  // non-finite check names it, instead of a layer picked from garbage.
  if (std::isnan(altitude_m)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return AtmosphereSample{nan, nan, nan, nan};
  }
  const double h = std::clamp(altitude_m, kMinAltitude_m, kMaxAltitude_m);
  const double H = geopotential_from_geometric_m(h);
  int b = kLayers - 1;
  while (b > 0 && H < kHb[b]) --b;  // layer 0 also covers -5..0 km
  const double dh = H - kHb[b];
  const double t_m = t_base_[b] + kLb[b] * dh;
  AtmosphereSample s;
  s.pressure_Pa = layer_pressure(p_base_[b], t_base_[b], kLb[b], dh);
  s.density_kgm3 = s.pressure_Pa * kM0 / (kRstar * t_m);
  s.temperature_K = t_m * us76_molecular_weight_ratio(h);
  s.sound_speed_mps = std::sqrt(kGamma * kRstar * t_m / kM0);
  return s;
}

}  // namespace pheagle
