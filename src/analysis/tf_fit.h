#pragma once
// Low-order transfer-function fit to a measured frequency response, the
// "low order equivalent system" step of the thesis's CIFER procedure (p. 79).
//
// Models (s = i w; the delay is optional):
//   gain:          K e^{-tau s}
//   first order:   K / (T s + 1) e^{-tau s}
//   second order:  K wn^2 / (s^2 + 2 zeta wn s + wn^2) e^{-tau s}
//   second order with a zero (the short-period LOES of pitch rate, MIL-STD-1797):
//                  K (s + 1/T_theta2) / (s^2 + 2 zeta wn s + wn^2) e^{-tau s}
//
// Cost, as CIFER's NAVFIT/DERIVID (Tischler & Remple, ch. 11):
//   J = 20/n sum_i W_g,i [ (|Hm| - |Hd|)_dB^2 + W_p (arg Hm - arg Hd)_deg^2 ]
//   W_g = [1.58 (1 - exp(-gamma^2))]^2,  W_p = 0.01745 (1 dB ~ 7.57 deg)
// over the n points whose coherence is at least min_coherence. J <= 100 is
// generally an acceptable fit, J <= 50 hardly distinguishable from the data.
// The phase error is arg(Hm / Hd), so no phase unwrapping can spoil it.
// Minimizer: Levenberg-Marquardt on log K, log T, log T_theta2, log wn,
// log zeta (positive by construction) and tau >= 0, from several starting
// points (the first from the -45 / -90 deg crossing), keeping the lowest cost.
#include <complex>
#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

#include "analysis/spectral.h"

namespace pheagle::analysis {

enum class TfModelKind { Gain, FirstOrder, SecondOrder, SecondOrderZero };
std::string_view to_string(TfModelKind kind);
TfModelKind parse_tf_model_kind(std::string_view text);  // "gain" | "first" | "second" | "second_zero"

struct LowOrderTf {
  TfModelKind kind = TfModelKind::SecondOrder;
  double gain = 1.0;      // K (negative for an inverted response)
  double t_s = 0.0;       // first-order time constant T
  double wn_radps = 0.0;  // second-order natural frequency
  double zeta = 0.0;      // second-order damping ratio
  double t_theta2_s = 0.0;  // SecondOrderZero: numerator zero at s = -1/T_theta2
  double delay_s = 0.0;   // tau of e^{-tau s}

  std::complex<double> eval(double w_radps) const;
  // Rational part in descending powers of s (delay_s is separate): ready for a
  // transfer-function block, which makes the fit a flyable model.
  std::vector<double> numerator() const;
  std::vector<double> denominator() const;
};

struct FitOptions {
  TfModelKind kind = TfModelKind::SecondOrder;
  bool fit_delay = false;
  double min_coherence = 0.6;  // CIFER's usual threshold on gamma^2
  double w_min_radps = 0.0;    // optional band limits on top of the coherence test
  double w_max_radps = std::numeric_limits<double>::infinity();
  double phase_weight = 0.01745;
  int max_iterations = 200;
};

struct FitResult {
  LowOrderTf model;
  double cost = 0.0;          // J above
  std::size_t points = 0;     // frequency points used
  double band_lo_radps = 0.0; // lowest / highest frequency used
  double band_hi_radps = 0.0;
  int iterations = 0;         // LM iterations of the winning start
};

// CIFER's rule of thumb (Tischler & Remple): J <= 100 acceptable, above that
// the model does not describe the data.
inline constexpr double kCiferAcceptableCost = 100.0;

// Fewer than (parameters + 1) points with enough coherence throws InputError.
FitResult fit_transfer_function(const FrequencyResponse& response, const FitOptions& options = {});

// J of a given model on the points that options would select.
double cifer_cost(const FrequencyResponse& response, const LowOrderTf& model,
                  const FitOptions& options = {});

}  // namespace pheagle::analysis
