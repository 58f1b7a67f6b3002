#pragma once
// Shared by the turbulence tests: a recorded run of the generator and
// band-averaged spectra of it and of an analytic model.
#include <algorithm>
#include <array>
#include <complex>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <vector>

#include "analysis/fft.h"
#include "analysis/spectral.h"
#include "fdm/weather/turbulence_generator.h"

namespace pheagle::weather::test {

// The six outputs of a run, one vector each, in the order u v w p q r.
using GustRecord = std::array<std::vector<double>, 6>;

inline GustRecord record_turbulence(const TurbulenceModel& model, std::uint64_t seed,
                                    std::size_t samples) {
  TurbulenceState state = make_turbulence_state(seed);
  // Start from the stationary process: run a few hundred correlation times first.
  for (int i = 0; i < 20000; ++i) turbulence_step(model, state);
  GustRecord rec;
  for (auto& v : rec) v.reserve(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    const GustSample g = turbulence_step(model, state);
    rec[0].push_back(g.u_fps);
    rec[1].push_back(g.v_fps);
    rec[2].push_back(g.w_fps);
    rec[3].push_back(g.p_radps);
    rec[4].push_back(g.q_radps);
    rec[5].push_back(g.r_radps);
  }
  return rec;
}

inline std::array<double, 6> as_array(const GustSpectra& g) { return {g.u, g.v, g.w, g.p, g.q, g.r}; }

// What a sampled record's one-sided spectrum converges to: the continuous
// spectrum folded at the sampling rate (exact discretization keeps the
// continuous covariance at the samples, so its spectrum is the aliased sum).
inline std::array<double, 6> aliased(const std::function<GustSpectra(double)>& phi, double omega,
                                     double dt_s) {
  const double ws = 2 * std::numbers::pi / dt_s;
  std::array<double, 6> sum{};
  for (int k = -200; k <= 200; ++k) {
    const double w = std::abs(omega + k * ws);
    if (w == 0) continue;
    const auto a = as_array(phi(w));
    for (std::size_t c = 0; c < 6; ++c) sum[c] += a[c];
  }
  return sum;
}

struct SpectrumComparison {
  std::vector<double> band_centre_radps;
  std::array<std::vector<double>, 6> ratio;        // estimate / analytic, per band
  std::vector<double> standard_error;              // expected relative 1-sigma error, per band
};

// Welch spectra (Hann, 50% overlap) of every seed's record averaged, then averaged over bands
// +-10% around log-spaced centres; the analytic (aliased) spectrum averaged
// over the same bins. The expected relative standard error of a band is
// 1 / sqrt(independent estimates): segments x independent bins in the band
// (bins 2 pi / window apart; Hann windows overlapping 50% count as about
// 0.95 of an independent segment each, Welch 1967).
// One-sided auto-spectral density (units^2 per rad/s) by Welch's method:
// Hann windows of `segment` samples overlapping by half, each transformed
// without padding (the same normalization as analysis::welch_spectra, which
// also computes the cross spectra these tests do not need).
struct AutoSpectrum {
  std::vector<double> freq_radps, density;
  int segments = 0;
};

inline AutoSpectrum welch_auto_spectrum(const std::vector<double>& x, double dt_s, std::size_t segment) {
  AutoSpectrum out;
  std::vector<double> window(segment);
  double u = 0;
  for (std::size_t k = 0; k < segment; ++k) {
    window[k] = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(segment));
    u += window[k] * window[k];
  }
  const std::size_t nfft = analysis::next_pow2(segment);
  out.density.assign(nfft / 2 + 1, 0.0);
  std::vector<std::complex<double>> buf(nfft);
  for (std::size_t start = 0; start + segment <= x.size(); start += segment / 2) {
    std::fill(buf.begin(), buf.end(), std::complex<double>(0, 0));
    for (std::size_t k = 0; k < segment; ++k) buf[k] = window[k] * x[start + k];
    analysis::fft_inplace(buf);
    for (std::size_t i = 0; i < out.density.size(); ++i) out.density[i] += std::norm(buf[i]);
    ++out.segments;
  }
  const double scale = 2 * dt_s / (2 * std::numbers::pi * u * out.segments);
  for (std::size_t i = 0; i < out.density.size(); ++i) {
    out.density[i] *= scale;
    out.freq_radps.push_back(2 * std::numbers::pi * static_cast<double>(i) / (static_cast<double>(nfft) * dt_s));
  }
  return out;
}

inline SpectrumComparison compare_spectra(const TurbulenceModel& model,
                                          const std::function<GustSpectra(double)>& phi,
                                          int seeds, std::size_t samples, double window_s,
                                          double lo_radps, double hi_radps, std::size_t bands) {
  const auto segment = static_cast<std::size_t>(std::lround(window_s / model.dt_s));
  std::array<std::vector<double>, 6> g;
  std::vector<double> freq;
  int segments = 0;
  for (int s = 0; s < seeds; ++s) {
    const GustRecord rec = record_turbulence(model, 1000 + static_cast<std::uint64_t>(s), samples);
    for (std::size_t c = 0; c < 6; ++c) {
      const AutoSpectrum sp = welch_auto_spectrum(rec[c], model.dt_s, segment);
      if (g[c].empty()) g[c].assign(sp.density.size(), 0.0);
      for (std::size_t i = 0; i < sp.density.size(); ++i) g[c][i] += sp.density[i] / seeds;
      freq = sp.freq_radps;
      if (c == 0) segments += sp.segments;
    }
  }
  SpectrumComparison out;
  const std::vector<double> centres = analysis::log_grid(lo_radps, hi_radps, bands);
  for (const double wc : centres) {
    std::array<double, 6> est{}, ana{};
    int bins = 0;
    for (std::size_t i = 0; i < freq.size(); ++i) {
      if (freq[i] < 0.9 * wc || freq[i] > 1.1 * wc) continue;
      const auto a = aliased(phi, freq[i], model.dt_s);
      for (std::size_t c = 0; c < 6; ++c) {
        est[c] += g[c][i];
        ana[c] += a[c];
      }
      ++bins;
    }
    if (bins == 0) continue;
    out.band_centre_radps.push_back(wc);
    for (std::size_t c = 0; c < 6; ++c) out.ratio[c].push_back(est[c] / ana[c]);
    const double independent_bins = std::max(1.0, 0.2 * wc / (2 * std::numbers::pi / window_s));
    out.standard_error.push_back(1.0 / std::sqrt(0.95 * segments * independent_bins));
  }
  return out;
}

}  // namespace pheagle::weather::test
