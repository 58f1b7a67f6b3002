#pragma once
// The continuous-turbulence shaping filters of MIL-F-8785C (Dryden) and
// MIL-HDBK-1797 (von Karman rational approximations), and the analytic
// spectra they shape white noise into. Taylor's frozen field: the airplane
// flies through a fixed gust field at V, so a spatial frequency Omega
// (rad/ft) is heard at omega = Omega V (rad/s).
//
// One-sided spectra in time, Phi(omega) (units^2 per rad/s; the integral
// over 0..inf is the variance), T = L / V:
// Dryden (MIL-F-8785C 3.7.2.2 and Table V):
//   Phi_u = sigma_u^2 (2 L_u / (pi V)) / (1 + (T_u omega)^2)
//   Phi_v = sigma_v^2 (L_v / (pi V)) (1 + 3 (T_v omega)^2) / (1 + (T_v omega)^2)^2   (w alike)
// von Karman (MIL-F-8785C 3.7.2.1), a = 1.339:
//   Phi_u = sigma_u^2 (2 L_u / (pi V)) / (1 + (a T_u omega)^2)^(5/6)
//   Phi_v = sigma_v^2 (L_v / (pi V)) (1 + 8/3 (a T_v omega)^2) / (1 + (a T_v omega)^2)^(11/6)   (w alike)
// Rotational terms (both forms; b = wing span):
//   Phi_p = sigma_w^2 0.8 / (V L_w) (pi L_w / (4 b))^(1/3) / (1 + (4 b omega / (pi V))^2)
//   Phi_q = (omega / V)^2 / (1 + (4 b omega / (pi V))^2) Phi_w
//   Phi_r = (omega / V)^2 / (1 + (3 b omega / (pi V))^2) Phi_v
// Signs: p_g, q_g, r_g are the rotation of the air (q_g = -dw_g/dx, r_g =
// dv_g/dx in the frozen field), so the aerodynamic rates are the body rates
// minus them (fdm/sixdof_model.h).
//
// Filters H(s), driven by white noise of one-sided density 1 per rad/s
// (|H(j omega)|^2 = Phi(omega)):
//   Dryden:  H_u = sigma_u sqrt(2 L_u/(pi V)) / (1 + T_u s)
//            H_v = sigma_v sqrt(L_v/(pi V)) (1 + sqrt(3) T_v s) / (1 + T_v s)^2   (w alike)
//   von Karman (MIL-HDBK-1797's approximations, written with 8785C's L):
//            H_u = sigma_u sqrt(2 L_u/(pi V)) (1 + 0.25 T_u s) / (1 + 1.357 T_u s + 0.1987 T_u^2 s^2)
//            H_v = sigma_v sqrt(L_v/(pi V)) (1 + 2.7478 T_v s + 0.3398 T_v^2 s^2)
//                  / (1 + 2.9958 T_v s + 1.9754 T_v^2 s^2 + 0.1539 T_v^3 s^3)   (w alike)
//   both:    H_p = sigma_w sqrt(0.8 / V) (pi / (4 b))^(1/6) / (L_w^(1/3) (1 + 4 b s / (pi V)))
//            H_q = -(s / V) / (1 + 4 b s / (pi V)) H_w,   H_r = (s / V) / (1 + 3 b s / (pi V)) H_v
// The von Karman filters are exact at omega -> 0 and fall as omega^-2
// where the true spectrum falls as omega^-5/3: tests state how far apart.
#include <array>
#include <complex>

#include "fdm/weather/turbulence_scales.h"

namespace pheagle::weather {

// gain * num(s) / den(s), coefficients ascending in s.
struct ShapingFilter {
  double gain = 0;
  int num_degree = 0, den_degree = 0;
  std::array<double, 4> num{}, den{};
};

// The four independent filters and the two lags that make q_g from w_g and
// r_g from v_g.
struct TurbulenceFilters {
  ShapingFilter u, v, w, p;
  double q_lag_s = 0, r_lag_s = 0;  // 4 b / (pi V), 3 b / (pi V)
  double airspeed_fps = 0;
};

// airspeed is clamped to >= kMinTurbulenceAirspeed_fps (the frozen-field
// model means nothing near hover); span must be positive.
inline constexpr double kMinTurbulenceAirspeed_fps = 10.0;
TurbulenceFilters turbulence_filters(TurbulenceForm form, const TurbulenceScales& scales,
                                     double airspeed_fps, double span_ft);

std::complex<double> frequency_response(const ShapingFilter& f, double omega_radps);

// The filters' own |H(j omega)|^2 for each of u, v, w, p, q, r.
struct GustSpectra {
  double u = 0, v = 0, w = 0, p = 0, q = 0, r = 0;
};
GustSpectra filter_spectra(const TurbulenceFilters& f, double omega_radps);

// The analytic spectra above (exact von Karman, not the approximation).
GustSpectra turbulence_spectra(TurbulenceForm form, const TurbulenceScales& scales,
                               double airspeed_fps, double span_ft, double omega_radps);

}  // namespace pheagle::weather
