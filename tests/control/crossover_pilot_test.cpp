// The paper pilot (control/crossover_pilot.h) closed around the crossover
// model's own plant K/s: the crossover frequency and phase margin measured
// from the closed-loop run against McRuer's analytic prediction.
#include "control/crossover_pilot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "sim/input_error.h"
#include "support/allocation_counter.h"

namespace pheagle {
namespace {

constexpr double kPi = std::numbers::pi;

// The analytic open loop K_p (T_L s + 1)/(T_I s + 1) e^(-tau s) / (T_N s + 1) * K / s.
std::complex<double> open_loop(const CrossoverPilotParams& p, double k_plant, double w) {
  const std::complex<double> s(0, w);
  return p.gain * (p.lead_s * s + 1.0) / (p.lag_s * s + 1.0) * std::exp(-p.delay_s * s) /
         (p.neuromuscular_s * s + 1.0) * k_plant / s;
}

struct Crossover {
  double omega_radps, phase_margin_deg;
};

// |L| = 1 by bisection on the analytic open loop (|L| falls with omega here).
Crossover analytic_crossover(const CrossoverPilotParams& p, double k_plant) {
  double lo = 1e-3, hi = 1e3;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (std::abs(open_loop(p, k_plant, mid)) > 1 ? lo : hi) = mid;
  }
  const double w = std::sqrt(lo * hi);
  return {w, 180.0 + std::arg(open_loop(p, k_plant, w)) * 180.0 / kPi};
}

// Flies the loop e = r - y, u = pilot(e), y' = K u (integrated per step)
// against a sum of sines r, each an integer number of cycles in the record
// (so a DFT at its frequency has no leakage), and measures L(j w) = Y / E at
// each sine once the start-up transient has died. Crossover: |L| = 1
// interpolated linearly in (log w, log |L|) between neighbouring sines;
// the phase there interpolated alike.
Crossover measured_crossover(const CrossoverPilotParams& p, double k_plant, double dt) {
  const CrossoverPilotModel m = make_crossover_pilot(p, dt);
  CrossoverPilotState st;
  const double record_s = 200.0, settle_s = 40.0;
  std::vector<double> w;
  for (int cycles = 30; cycles <= 320; cycles += 5) w.push_back(2 * kPi * cycles / record_s);
  const auto n_settle = static_cast<long>(settle_s / dt), n = static_cast<long>(record_s / dt);
  std::vector<std::complex<double>> e_dft(w.size()), y_dft(w.size());
  double y = 0;
  for (long k = -n_settle; k < n; ++k) {
    const double t = static_cast<double>(k) * dt;
    double r = 0;
    for (const double wi : w) r += 0.1 * std::sin(wi * t);
    const double e = r - y;
    const double u = crossover_pilot_step(m, st, e);
    if (k >= 0) {
      for (std::size_t i = 0; i < w.size(); ++i) {
        const std::complex<double> basis = std::exp(std::complex<double>(0, -w[i] * t));
        e_dft[i] += e * basis;
        y_dft[i] += y * basis;
      }
    }
    y += k_plant * u * dt;
  }
  for (std::size_t i = 0; i + 1 < w.size(); ++i) {
    const std::complex<double> l0 = y_dft[i] / e_dft[i], l1 = y_dft[i + 1] / e_dft[i + 1];
    if (std::abs(l0) >= 1 && std::abs(l1) < 1) {
      const double f = std::log(std::abs(l0)) / (std::log(std::abs(l0)) - std::log(std::abs(l1)));
      const double wc = std::exp(std::log(w[i]) + f * (std::log(w[i + 1]) - std::log(w[i])));
      const double ph0 = std::arg(l0), ph1 = std::arg(l1);
      return {wc, 180.0 + (ph0 + f * (ph1 - ph0)) * 180.0 / kPi};
    }
  }
  return {0, 0};
}

CrossoverPilotParams pilot(double gain, double lead_s, double lag_s, double delay_s,
                           double neuromuscular_s) {
  CrossoverPilotParams p;
  p.gain = gain;
  p.lead_s = lead_s;
  p.lag_s = lag_s;
  p.delay_s = delay_s;
  p.neuromuscular_s = neuromuscular_s;
  return p;
}

// Tolerances: 1% and 1 deg; the discrete loop (dt 1 ms) adds about
// omega_c dt = 0.2 deg of phase, the interpolation between sines 0.1%.
void expect_measured_crossover_is(const Crossover& predicted, const CrossoverPilotParams& p,
                                  double k_plant) {
  const Crossover measured = measured_crossover(p, k_plant, 0.001);
  EXPECT_NEAR(measured.omega_radps, predicted.omega_radps, 0.01 * predicted.omega_radps);
  EXPECT_NEAR(measured.phase_margin_deg, predicted.phase_margin_deg, 1.0);
}

// The crossover model itself: plant K/s, no equalization, 0.1 s delay, 0.1 s
// neuromuscular lag. By hand: K_p K = 4 = omega_c sqrt(1 + 0.01 omega_c^2)
// gives omega_c = 3.746 rad/s, phase margin 90 - 21.46 - 20.53 = 48.0 deg.
TEST(CrossoverPilot, ClosedAroundKOverSMeetsTheCrossoverPrediction) {
  const CrossoverPilotParams p = pilot(2.0, 0.0, 0.0, 0.1, 0.1);
  const Crossover predicted = analytic_crossover(p, 2.0);
  EXPECT_NEAR(predicted.omega_radps, 3.746, 0.001);
  EXPECT_NEAR(predicted.phase_margin_deg, 48.0, 0.05);
  expect_measured_crossover_is(predicted, p, 2.0);
}

// With lead and lag (a pilot equalizing) and more delay: the same measure
// against the analytic loop with its lead-lag.
TEST(CrossoverPilot, LeadLagAndLongerDelayAlsoMatchTheAnalyticLoop) {
  const CrossoverPilotParams p = pilot(1.5, 0.4, 0.1, 0.25, 0.08);
  expect_measured_crossover_is(analytic_crossover(p, 1.5), p, 1.5);
}

TEST(CrossoverPilot, DelayIsExactForWholeAndFractionalSamples) {
  CrossoverPilotParams p;
  p.gain = 1.0;
  p.neuromuscular_s = 0.0;
  p.delay_s = 0.035;  // 3.5 steps of 10 ms
  const CrossoverPilotModel m = make_crossover_pilot(p, 0.01);
  CrossoverPilotState st;
  // A ramp e = k is delayed by 3.5 samples: the output is k - 3.5 once it is under way.
  double out = 0;
  for (int k = 0; k < 20; ++k) out = crossover_pilot_step(m, st, k);
  EXPECT_NEAR(out, 19 - 3.5, 1e-12);
}

TEST(CrossoverPilot, BadParametersAreInputErrorsAndTheStepAllocatesNothing) {
  CrossoverPilotParams p;
  p.delay_s = -0.1;
  EXPECT_THROW(make_crossover_pilot(p, 0.01), InputError);
  p.delay_s = 20.0;
  EXPECT_THROW(make_crossover_pilot(p, 0.01), InputError);
  p.delay_s = 0.2;
  EXPECT_THROW(make_crossover_pilot(p, 0.0), InputError);
  const CrossoverPilotModel m = make_crossover_pilot(p, 0.01);
  CrossoverPilotState st;
  double sink = 0;
  pheagle::testing::AllocationCounter counter;
  for (int k = 0; k < 1000; ++k) sink += crossover_pilot_step(m, st, std::sin(0.01 * k));
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace pheagle
