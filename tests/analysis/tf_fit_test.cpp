#include "analysis/tf_fit.h"

#include <cmath>

#include <gtest/gtest.h>

#include "analysis/identification.h"
#include "analysis/test_signals.h"
#include "sim/input_error.h"

namespace pheagle::analysis {
namespace {

constexpr double kDt = 0.02;
// Thesis p. 79-80 (Roskam's Cessna 172): 36.3271 / (s^2 + 8.2998 s + 36.3271),
// wn = 6.0272 rad/s, zeta = 0.68852.
constexpr double kWn = 6.0272;
constexpr double kZeta = 0.68852;

double c172_wn() { return std::sqrt(36.3271); }
double c172_zeta() { return 8.2998 / (2.0 * std::sqrt(36.3271)); }

TEST(TfFit, ThesisNumbersAreConsistent) {
  EXPECT_NEAR(c172_wn(), kWn, 1e-4);
  EXPECT_NEAR(c172_zeta(), kZeta, 1e-5);
}

TEST(TfFit, C172ChirpRecoversWnAndZeta) {
  // The thesis sweep (0.2..12 rad/s, 60 s, dt 0.02 s) from trim, with 5 s of
  // trim recorded after it as `pheagle sweep` does by default.
  auto u = test::thesis_chirp();
  u.resize(u.size() + 250, 0.0);
  const auto q = test::simulate_second_order(u, kDt, 1.0, c172_wn(), c172_zeta());
  const Identification id = identify(u, q, kDt);
  EXPECT_NEAR(id.fit.model.wn_radps, kWn, 0.02 * kWn);
  EXPECT_NEAR(id.fit.model.zeta, kZeta, 0.02 * kZeta);
  EXPECT_NEAR(id.fit.model.gain, 1.0, 0.02);
  EXPECT_LT(id.fit.cost, 5.0);  // far inside CIFER's "good" J <= 50
  EXPECT_GE(id.fit.points, 100U);
}

TEST(TfFit, C172BareSixtySecondRecordWithBandLimit) {
  // Exactly the thesis's 3001 samples, no lead-out: fit up to 0.85 w1.
  const auto u = test::thesis_chirp();
  const auto q = test::simulate_second_order(u, kDt, 1.0, c172_wn(), c172_zeta());
  IdentifyOptions o;
  o.fit.w_max_radps = 10.0;
  const Identification id = identify(u, q, kDt, o);
  EXPECT_NEAR(id.fit.model.wn_radps, kWn, 0.02 * kWn);
  EXPECT_NEAR(id.fit.model.zeta, kZeta, 0.02 * kZeta);
  EXPECT_LE(id.fit.band_hi_radps, 10.0);
}

TEST(TfFit, C172WithMeasurementNoise) {
  auto u = test::thesis_chirp();
  u.resize(u.size() + 250, 0.0);
  auto q = test::simulate_second_order(u, kDt, 1.0, c172_wn(), c172_zeta());
  // Sensor noise, white to Nyquist: 50 % of the response RMS on the output,
  // 5 % of the input RMS on the input.
  const auto nq = test::white_noise(q.size(), 0.50 * test::rms(q), 11);
  const auto nu = test::white_noise(u.size(), 0.05 * test::rms(u), 12);
  for (std::size_t k = 0; k < q.size(); ++k) {
    q[k] += nq[k];
    u[k] += nu[k];
  }
  const Identification id = identify(u, q, kDt);
  EXPECT_NEAR(id.fit.model.wn_radps, kWn, 0.03 * kWn);
  EXPECT_NEAR(id.fit.model.zeta, kZeta, 0.05 * kZeta);
  // The noise shows in the coherence: no longer ~1 everywhere.
  double min_coh = 1.0;
  for (double c : id.response.coherence) min_coh = std::min(min_coh, c);
  EXPECT_LT(min_coh, 0.9);
}

TEST(TfFit, PureTimeDelay) {
  // y(t) = 2 u(t - 0.1 s): a gain-and-delay model recovers both.
  auto u = test::thesis_chirp();
  u.resize(u.size() + 250, 0.0);
  auto y = test::delayed(u, 5);
  for (double& v : y) v *= 2.0;
  IdentifyOptions o;
  o.fit.kind = TfModelKind::Gain;
  o.fit.fit_delay = true;
  const Identification id = identify(u, y, kDt, o);
  EXPECT_NEAR(id.fit.model.delay_s, 0.1, 0.002);
  EXPECT_NEAR(id.fit.model.gain, 2.0, 0.02);
}

TEST(TfFit, SecondOrderWithDelay) {
  auto u = test::thesis_chirp();
  u.resize(u.size() + 250, 0.0);
  const auto q = test::delayed(test::simulate_second_order(u, kDt, 1.0, c172_wn(), c172_zeta()), 4);
  IdentifyOptions o;
  o.fit.fit_delay = true;
  const Identification id = identify(u, q, kDt, o);
  EXPECT_NEAR(id.fit.model.delay_s, 0.08, 0.01);
  EXPECT_NEAR(id.fit.model.wn_radps, kWn, 0.02 * kWn);
  EXPECT_NEAR(id.fit.model.zeta, kZeta, 0.03 * kZeta);
}

TEST(TfFit, FirstOrderOnSyntheticResponse) {
  // Exact data, no estimation: -3 / (0.4 s + 1), an inverted response.
  FrequencyResponse r;
  r.freq_radps = log_grid(0.1, 50.0, 60);
  for (double w : r.freq_radps) {
    r.h.push_back(-3.0 / (std::complex<double>(0.0, 0.4 * w) + 1.0));
    r.coherence.push_back(1.0);
  }
  FitOptions o;
  o.kind = TfModelKind::FirstOrder;
  const FitResult f = fit_transfer_function(r, o);
  EXPECT_NEAR(f.model.gain, -3.0, 1e-4);
  EXPECT_NEAR(f.model.t_s, 0.4, 1e-5);
  EXPECT_LT(f.cost, 1e-6);
  EXPECT_EQ(f.model.denominator(), (std::vector<double>{f.model.t_s, 1.0}));
}

// The pitch-rate LOES q/de = K (s + 1/T_theta2) e^{-tau s} / (s^2 + 2 zeta wn s + wn^2),
// written here from its definition (not through LowOrderTf::eval), with
// short-period numbers of a light aircraft: an inverted response (K < 0).
std::complex<double> pitch_loes(double w, double k, double t_theta2, double zeta, double wn, double tau) {
  const std::complex<double> s(0.0, w);
  return k * (s + 1.0 / t_theta2) * std::exp(-tau * s) / (s * s + 2.0 * zeta * wn * s + wn * wn);
}

TEST(TfFit, SecondOrderWithZeroAndDelayRecoversEveryParameter) {
  constexpr double kK = -12.5, kTTheta2 = 0.8, kZetaSp = 0.55, kWnSp = 3.6, kTau = 0.06;
  FrequencyResponse r;
  r.freq_radps = log_grid(0.3, 30.0, 80);
  for (double w : r.freq_radps) {
    r.h.push_back(pitch_loes(w, kK, kTTheta2, kZetaSp, kWnSp, kTau));
    r.coherence.push_back(1.0);
  }
  FitOptions o;
  o.kind = parse_tf_model_kind("second_zero");
  o.fit_delay = true;
  const FitResult f = fit_transfer_function(r, o);
  EXPECT_EQ(f.model.kind, TfModelKind::SecondOrderZero);
  EXPECT_NEAR(f.model.gain, kK, 1e-3 * std::abs(kK));
  EXPECT_NEAR(f.model.t_theta2_s, kTTheta2, 1e-3 * kTTheta2);
  EXPECT_NEAR(f.model.zeta, kZetaSp, 1e-3 * kZetaSp);
  EXPECT_NEAR(f.model.wn_radps, kWnSp, 1e-3 * kWnSp);
  EXPECT_NEAR(f.model.delay_s, kTau, 1e-4);
  EXPECT_LT(f.cost, 1e-6);
  // The polynomials a transfer_function block gets: K s + K / T_theta2 over the
  // short-period characteristic polynomial.
  const auto num = f.model.numerator();
  const auto den = f.model.denominator();
  ASSERT_EQ(num.size(), 2U);
  ASSERT_EQ(den.size(), 3U);
  EXPECT_NEAR(num[1] / num[0], 1.0 / kTTheta2, 1e-3);
  EXPECT_NEAR(den[1], 2.0 * kZetaSp * kWnSp, 1e-3);
  EXPECT_NEAR(den[2], kWnSp * kWnSp, 1e-2);
}

TEST(TfFit, SecondOrderWithZeroWithoutDelayFromAChirp) {
  // Time domain: a 2nd-order plant with a zero is (s + a) G(s), i.e. a y + dy/dt
  // of the pure 2nd-order response; simulated, estimated by Welch, then fitted.
  auto u = test::thesis_chirp();
  u.resize(u.size() + 250, 0.0);
  const double a = 1.0 / 0.8;
  const auto y2 = test::simulate_second_order(u, kDt, 1.0, c172_wn(), c172_zeta());
  std::vector<double> q(y2.size());
  for (std::size_t k = 0; k < q.size(); ++k) {
    // Central difference: no phase lag, a gain error under 0.5 % below 8 rad/s.
    const double dy = (k == 0 || k + 1 == q.size()) ? 0.0 : (y2[k + 1] - y2[k - 1]) / (2.0 * kDt);
    q[k] = a * y2[k] + dy;
  }
  IdentifyOptions o;
  o.fit.kind = TfModelKind::SecondOrderZero;
  o.fit.w_max_radps = 8.0;
  const Identification id = identify(u, q, kDt, o);
  // gain 1 * wn^2 (simulate_second_order is K wn^2 / (...)), zero at -a.
  EXPECT_NEAR(id.fit.model.wn_radps, kWn, 0.03 * kWn);
  EXPECT_NEAR(id.fit.model.zeta, kZeta, 0.05 * kZeta);
  EXPECT_NEAR(id.fit.model.t_theta2_s, 0.8, 0.05 * 0.8);
  EXPECT_NEAR(id.fit.model.gain, kWn * kWn, 0.05 * kWn * kWn);
}

TEST(TfFit, CostFollowsTheCiferFormula) {
  // One point, gamma^2 = 1, the model 1 dB high and 10 deg late:
  // J = 20 * [1.58 (1 - e^-1)]^2 * (1 + 0.01745 * 100).
  FrequencyResponse r;
  r.freq_radps = {1.0};
  r.h = {1.0};
  r.coherence = {1.0};
  LowOrderTf m;
  m.kind = TfModelKind::Gain;
  m.gain = std::pow(10.0, 1.0 / 20.0);
  m.delay_s = 10.0 * std::acos(-1.0) / 180.0;
  const double wg = std::pow(1.58 * (1.0 - std::exp(-1.0)), 2);
  FitOptions o;
  o.min_coherence = 0.0;
  EXPECT_NEAR(cifer_cost(r, m, o), 20.0 * wg * (1.0 + 0.01745 * 100.0), 1e-9);
}

TEST(TfFit, TooFewCoherentPointsIsAnInputError) {
  FrequencyResponse r;
  r.freq_radps = {1.0, 2.0, 3.0};
  r.h = {1.0, 1.0, 1.0};
  r.coherence = {0.9, 0.1, 0.2};
  EXPECT_THROW(fit_transfer_function(r), InputError);
  r.coherence = {0.9};
  EXPECT_THROW(fit_transfer_function(r), InputError);  // mismatched lengths
  EXPECT_THROW(parse_tf_model_kind("third"), InputError);
  EXPECT_THROW(identify(std::vector<double>(100, 0.0), std::vector<double>(100, 0.0), kDt),
               InputError);  // 2 s record: shorter than twice every window
}

}  // namespace
}  // namespace pheagle::analysis
