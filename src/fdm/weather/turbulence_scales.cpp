#include "fdm/weather/turbulence_scales.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/units.h"

namespace pheagle::weather {

namespace {

// MIL-F-8785C, probability of exceedance of the turbulence
// intensity against altitude (the rows used: 1e-2, 1e-3, 1e-5).
constexpr std::array<double, 12> kPoeAlt_ft = {500,   1750,  3750,  7500,  15000, 25000,
                                                35000, 45000, 55000, 65000, 75000, 80000};
constexpr std::array<double, 12> kLight_fps = {6.6, 6.9, 7.4, 6.7, 4.6, 2.7,
                                               0.4, 0.0, 0.0, 0.0, 0.0, 0.0};
constexpr std::array<double, 12> kModerate_fps = {8.6, 9.6, 10.6, 10.1, 8.0, 6.6,
                                                  5.0, 4.2, 2.7,  0.0,  0.0, 0.0};
constexpr std::array<double, 12> kSevere_fps = {15.6, 17.6, 23.0, 23.6, 22.1, 20.0,
                                                16.0, 15.1, 12.1, 7.9,  6.2,  5.1};

constexpr double kLowAltitudeTop_ft = 1000;
constexpr double kHighAltitudeBottom_ft = 2000;

double interpolate(const std::array<double, 12>& y, double alt_ft) {
  const double h = std::clamp(alt_ft, kPoeAlt_ft.front(), kPoeAlt_ft.back());
  std::size_t i = 1;
  while (i + 1 < kPoeAlt_ft.size() && kPoeAlt_ft[i] < h) ++i;
  const double f = (h - kPoeAlt_ft[i - 1]) / (kPoeAlt_ft[i] - kPoeAlt_ft[i - 1]);
  return y[i - 1] + f * (y[i] - y[i - 1]);
}

TurbulenceScales blend(const TurbulenceScales& a, const TurbulenceScales& b, double f) {
  const auto mix = [f](double x, double y) { return x + f * (y - x); };
  return {mix(a.sigma_u_fps, b.sigma_u_fps), mix(a.sigma_v_fps, b.sigma_v_fps),
          mix(a.sigma_w_fps, b.sigma_w_fps), mix(a.lu_ft, b.lu_ft),
          mix(a.lv_ft, b.lv_ft),             mix(a.lw_ft, b.lw_ft)};
}

}  // namespace

double wind_at_20ft_fps(TurbulenceSeverity severity) {
  switch (severity) {
    case TurbulenceSeverity::kLight: return 15 * kFpsPerKt;
    case TurbulenceSeverity::kModerate: return 30 * kFpsPerKt;
    case TurbulenceSeverity::kSevere: return 45 * kFpsPerKt;
  }
  return 0;
}

TurbulenceScales low_altitude_scales(double alt_ft, double w20_fps) {
  const double h = std::clamp(alt_ft, 10.0, kLowAltitudeTop_ft);
  const double k = 0.177 + 0.000823 * h;
  TurbulenceScales s;
  s.lw_ft = h;
  s.lu_ft = s.lv_ft = h / std::pow(k, 1.2);
  s.sigma_w_fps = 0.1 * w20_fps;
  s.sigma_u_fps = s.sigma_v_fps = s.sigma_w_fps / std::pow(k, 0.4);
  return s;
}

TurbulenceScales high_altitude_scales(TurbulenceForm form, TurbulenceSeverity severity,
                                      double alt_ft) {
  const std::array<double, 12>& table = severity == TurbulenceSeverity::kLight ? kLight_fps
                                        : severity == TurbulenceSeverity::kModerate
                                            ? kModerate_fps
                                            : kSevere_fps;
  const double sigma = interpolate(table, alt_ft);
  const double l = form == TurbulenceForm::kDryden ? 1750.0 : 2500.0;
  return {sigma, sigma, sigma, l, l, l};
}

TurbulenceScales turbulence_scales(TurbulenceForm form, TurbulenceSeverity severity,
                                   double alt_ft) {
  const double w20 = wind_at_20ft_fps(severity);
  if (alt_ft <= kLowAltitudeTop_ft) return low_altitude_scales(alt_ft, w20);
  if (alt_ft >= kHighAltitudeBottom_ft) return high_altitude_scales(form, severity, alt_ft);
  const double f = (alt_ft - kLowAltitudeTop_ft) / (kHighAltitudeBottom_ft - kLowAltitudeTop_ft);
  return blend(low_altitude_scales(kLowAltitudeTop_ft, w20),
               high_altitude_scales(form, severity, kHighAltitudeBottom_ft), f);
}

}  // namespace pheagle::weather
