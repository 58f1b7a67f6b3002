#include "fdm/weather/turbulence_filters.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/input_error.h"

namespace pheagle::weather {

namespace {

constexpr double kPi = std::numbers::pi;

ShapingFilter dryden_longitudinal(double sigma, double l_ft, double v_fps) {
  const double t = l_ft / v_fps;
  return {sigma * std::sqrt(2 * l_ft / (kPi * v_fps)), 0, 1, {1, 0, 0, 0}, {1, t, 0, 0}};
}

ShapingFilter dryden_transverse(double sigma, double l_ft, double v_fps) {
  const double t = l_ft / v_fps;
  return {sigma * std::sqrt(l_ft / (kPi * v_fps)), 1, 2, {1, std::sqrt(3.0) * t, 0, 0},
          {1, 2 * t, t * t, 0}};
}

ShapingFilter von_karman_longitudinal(double sigma, double l_ft, double v_fps) {
  const double t = l_ft / v_fps;
  return {sigma * std::sqrt(2 * l_ft / (kPi * v_fps)), 1, 2, {1, 0.25 * t, 0, 0},
          {1, 1.357 * t, 0.1987 * t * t, 0}};
}

ShapingFilter von_karman_transverse(double sigma, double l_ft, double v_fps) {
  const double t = l_ft / v_fps;
  return {sigma * std::sqrt(l_ft / (kPi * v_fps)), 2, 3, {1, 2.7478 * t, 0.3398 * t * t, 0},
          {1, 2.9958 * t, 1.9754 * t * t, 0.1539 * t * t * t}};
}

ShapingFilter roll_filter(double sigma_w, double lw_ft, double v_fps, double span_ft) {
  const double gain =
      sigma_w * std::sqrt(0.8 / v_fps) * std::pow(kPi / (4 * span_ft), 1.0 / 6.0) / std::cbrt(lw_ft);
  return {gain, 0, 1, {1, 0, 0, 0}, {1, 4 * span_ft / (kPi * v_fps), 0, 0}};
}

std::complex<double> polynomial(const std::array<double, 4>& c, int degree, double omega) {
  std::complex<double> value = 0;
  const std::complex<double> s(0, omega);
  for (int k = degree; k >= 0; --k) value = value * s + c[static_cast<std::size_t>(k)];
  return value;
}

// (omega / V)^2 / (1 + (tau omega)^2): the rate lag's gain on a rotational term.
double rate_lag_gain2(double omega, double v_fps, double tau_s) {
  const double k = omega / v_fps;
  return k * k / (1 + tau_s * tau_s * omega * omega);
}

}  // namespace

TurbulenceFilters turbulence_filters(TurbulenceForm form, const TurbulenceScales& s,
                                     double airspeed_fps, double span_ft) {
  PHEAGLE_ASSERT(span_ft > 0 && s.lu_ft > 0 && s.lv_ft > 0 && s.lw_ft > 0);
  const double v = std::max(airspeed_fps, kMinTurbulenceAirspeed_fps);
  TurbulenceFilters f;
  f.airspeed_fps = v;
  if (form == TurbulenceForm::kDryden) {
    f.u = dryden_longitudinal(s.sigma_u_fps, s.lu_ft, v);
    f.v = dryden_transverse(s.sigma_v_fps, s.lv_ft, v);
    f.w = dryden_transverse(s.sigma_w_fps, s.lw_ft, v);
  } else {
    f.u = von_karman_longitudinal(s.sigma_u_fps, s.lu_ft, v);
    f.v = von_karman_transverse(s.sigma_v_fps, s.lv_ft, v);
    f.w = von_karman_transverse(s.sigma_w_fps, s.lw_ft, v);
  }
  f.p = roll_filter(s.sigma_w_fps, s.lw_ft, v, span_ft);
  f.q_lag_s = 4 * span_ft / (kPi * v);
  f.r_lag_s = 3 * span_ft / (kPi * v);
  return f;
}

std::complex<double> frequency_response(const ShapingFilter& f, double omega_radps) {
  return f.gain * polynomial(f.num, f.num_degree, omega_radps) /
         polynomial(f.den, f.den_degree, omega_radps);
}

GustSpectra filter_spectra(const TurbulenceFilters& f, double omega) {
  GustSpectra g;
  g.u = std::norm(frequency_response(f.u, omega));
  g.v = std::norm(frequency_response(f.v, omega));
  g.w = std::norm(frequency_response(f.w, omega));
  g.p = std::norm(frequency_response(f.p, omega));
  g.q = rate_lag_gain2(omega, f.airspeed_fps, f.q_lag_s) * g.w;
  g.r = rate_lag_gain2(omega, f.airspeed_fps, f.r_lag_s) * g.v;
  return g;
}

GustSpectra turbulence_spectra(TurbulenceForm form, const TurbulenceScales& s,
                               double airspeed_fps, double span_ft, double omega) {
  const double v = std::max(airspeed_fps, kMinTurbulenceAirspeed_fps);
  const auto longitudinal = [&](double sigma, double l) {
    const double x = l * omega / v;
    const double base = sigma * sigma * 2 * l / (kPi * v);
    return form == TurbulenceForm::kDryden ? base / (1 + x * x)
                                           : base / std::pow(1 + 1.339 * 1.339 * x * x, 5.0 / 6.0);
  };
  const auto transverse = [&](double sigma, double l) {
    const double x = l * omega / v;
    const double base = sigma * sigma * l / (kPi * v);
    if (form == TurbulenceForm::kDryden) return base * (1 + 3 * x * x) / ((1 + x * x) * (1 + x * x));
    const double ax2 = 1.339 * 1.339 * x * x;
    return base * (1 + 8.0 / 3.0 * ax2) / std::pow(1 + ax2, 11.0 / 6.0);
  };
  GustSpectra g;
  g.u = longitudinal(s.sigma_u_fps, s.lu_ft);
  g.v = transverse(s.sigma_v_fps, s.lv_ft);
  g.w = transverse(s.sigma_w_fps, s.lw_ft);
  const double roll_lag = 4 * span_ft * omega / (kPi * v);
  g.p = s.sigma_w_fps * s.sigma_w_fps * 0.8 / (v * s.lw_ft) *
        std::cbrt(kPi * s.lw_ft / (4 * span_ft)) / (1 + roll_lag * roll_lag);
  g.q = rate_lag_gain2(omega, v, 4 * span_ft / (kPi * v)) * g.w;
  g.r = rate_lag_gain2(omega, v, 3 * span_ft / (kPi * v)) * g.v;
  return g;
}

}  // namespace pheagle::weather
