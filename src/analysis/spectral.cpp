#include "analysis/spectral.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "analysis/fft.h"
#include "sim/input_error.h"

namespace pheagle::analysis {
namespace {

constexpr double kPi = std::numbers::pi;

void check_records(const std::vector<double>& x, const std::vector<double>& y, double dt_s) {
  if (x.size() != y.size()) {
    throw InputError(SourcePlace{}, "output record length", "the input's length " +
                     std::to_string(x.size()) + " samples", std::to_string(y.size()));
  }
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw InputError(SourcePlace{}, "sample interval dt s", "a positive number",
                     fmt::format("{}", dt_s));
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      throw InputError(SourcePlace{}, fmt::format("sample {}", i), "finite values", "NaN or inf");
    }
  }
}

std::vector<double> hann(std::size_t n) {
  // Periodic Hann: the form whose 50 % overlapped copies sum to a constant.
  std::vector<double> w(n);
  for (std::size_t k = 0; k < n; ++k) {
    w[k] = 0.5 - 0.5 * std::cos(2.0 * kPi * static_cast<double>(k) / static_cast<double>(n));
  }
  return w;
}

// Linear interpolation of v (on the uniform bins k * dw) at w.
template <typename T>
T at(const std::vector<T>& v, double dw, double w) {
  const double pos = w / dw;
  if (!(pos >= 0.0 && pos < static_cast<double>(v.size()))) return pos < 0.0 ? v.front() : v.back();  // NaN: the end
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= v.size()) return v.back();
  const double f = pos - static_cast<double>(i);
  return v[i] * (1.0 - f) + v[i + 1] * f;
}

void check_grid(const std::vector<double>& grid, double nyquist_radps) {
  if (grid.empty()) throw InputError(SourcePlace{}, "frequency grid", "at least one point", "none");
  for (std::size_t i = 0; i < grid.size(); ++i) {
    if (!(grid[i] > 0.0) || grid[i] > nyquist_radps * (1.0 + 1e-12) ||
        (i > 0 && !(grid[i] > grid[i - 1]))) {
      throw InputError(SourcePlace{}, fmt::format("frequency grid point {} rad/s", i),
                       fmt::format("ascending values in (0, {:.6g}] (Nyquist)", nyquist_radps),
                       fmt::format("{}", grid[i]));
    }
  }
}

// H, gamma^2, magnitude, unwrapped phase and random error from densities.
FrequencyResponse from_densities(std::vector<double> grid, std::vector<double> gxx,
                                 std::vector<double> gyy, std::vector<std::complex<double>> gxy,
                                 double n_segments) {
  FrequencyResponse r;
  const std::size_t n = grid.size();
  r.freq_radps = std::move(grid);
  r.h.resize(n);
  r.mag_db.resize(n);
  r.coherence.resize(n);
  r.random_error.resize(n);
  std::vector<double> phase(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double denom = gxx[i] * gyy[i];
    r.h[i] = gxx[i] > 0.0 ? gxy[i] / gxx[i] : std::complex<double>(0.0, 0.0);
    r.coherence[i] = denom > 0.0 ? std::clamp(std::norm(gxy[i]) / denom, 0.0, 1.0) : 0.0;
    r.mag_db[i] = 20.0 * std::log10(std::max(std::abs(r.h[i]), 1e-300));
    phase[i] = std::arg(r.h[i]) * 180.0 / kPi;
    const double g = std::sqrt(r.coherence[i]);
    r.random_error[i] = g > 0.0 ? std::sqrt(1.0 - r.coherence[i]) / (g * std::sqrt(2.0 * n_segments))
                                : 1.0;
  }
  r.phase_deg = unwrap_deg(phase);
  r.gxx = std::move(gxx);
  r.gyy = std::move(gyy);
  return r;
}

}  // namespace

std::vector<double> unwrap_deg(const std::vector<double>& phase_deg) {
  std::vector<double> out = phase_deg;
  double offset = 0.0;
  for (std::size_t i = 1; i < out.size(); ++i) {
    const double step = phase_deg[i] - phase_deg[i - 1];
    offset -= 360.0 * std::round(step / 360.0);
    out[i] = phase_deg[i] + offset;
  }
  return out;
}

std::vector<double> log_grid(double lo, double hi, std::size_t n) {
  if (!(lo > 0.0) || !(hi > lo) || n < 2) {
    throw InputError(SourcePlace{}, "log frequency grid",
                     "0 < lo < hi rad/s and at least 2 points",
                     fmt::format("lo {} hi {} n {}", lo, hi, n));
  }
  std::vector<double> g(n);
  const double a = std::log10(lo), b = std::log10(hi);
  for (std::size_t i = 0; i < n; ++i) {
    g[i] = std::pow(10.0, a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1));
  }
  g.front() = lo;
  g.back() = hi;
  return g;
}

Spectra welch_spectra(const std::vector<double>& x, const std::vector<double>& y, double dt_s,
                      const WelchOptions& options) {
  check_records(x, y, dt_s);
  // Compared as a double first: a window of 1e300 s is no size_t.
  const double seg_samples = std::round(options.window_s / dt_s);
  const bool seg_ok = seg_samples >= 8 && seg_samples <= static_cast<double>(x.size());
  const auto seg = seg_ok ? static_cast<std::size_t>(seg_samples) : 0;
  if (!seg_ok) {
    throw InputError(SourcePlace{}, "spectral window s",
                     fmt::format("between {} and {} s (8 samples .. the record)", 8 * dt_s,
                                 static_cast<double>(x.size()) * dt_s),
                     fmt::format("{}", options.window_s));
  }
  if (!(options.overlap >= 0.0 && options.overlap <= 0.95)) {
    throw InputError(SourcePlace{}, "window overlap", "a fraction in [0, 0.95]",
                     fmt::format("{}", options.overlap));
  }
  if (options.zero_pad_factor < 1) {
    throw InputError(SourcePlace{}, "zero pad factor", "1 or more",
                     std::to_string(options.zero_pad_factor));
  }
  const std::size_t nfft = next_pow2(seg * static_cast<std::size_t>(options.zero_pad_factor));
  const auto step = std::max<std::size_t>(
      1, static_cast<std::size_t>(std::llround(static_cast<double>(seg) * (1.0 - options.overlap))));
  const std::vector<double> w = hann(seg);
  double u = 0.0;
  for (double wk : w) u += wk * wk;

  const std::size_t nbins = nfft / 2 + 1;
  Spectra s;
  s.window_s = static_cast<double>(seg) * dt_s;
  s.gxx.assign(nbins, 0.0);
  s.gyy.assign(nbins, 0.0);
  s.gxy.assign(nbins, {0.0, 0.0});
  std::vector<std::complex<double>> bx(nfft), by(nfft);
  FftPlan fft(nfft);
  // The offsets (record means, or the trim values) are removed once for the whole
  // record, not per segment: per-segment means of a sweep differ between x and y
  // (y lags) and would bias the lowest frequencies, where a sweep is weakest.
  std::vector<double> xs, ys;
  const std::size_t lead = options.starts_from_trim ? seg / 2 : 0;
  xs.reserve(lead + x.size());
  ys.reserve(lead + y.size());
  double mx = x.front(), my = y.front();
  if (!options.starts_from_trim) {
    mx = my = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      mx += x[k];
      my += y[k];
    }
    mx /= static_cast<double>(x.size());
    my /= static_cast<double>(y.size());
  }
  xs.assign(lead, 0.0);
  ys.assign(lead, 0.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    xs.push_back(x[k] - mx);
    ys.push_back(y[k] - my);
  }
  for (std::size_t start = 0; start + seg <= xs.size(); start += step) {
    std::fill(bx.begin(), bx.end(), std::complex<double>(0.0, 0.0));
    std::fill(by.begin(), by.end(), std::complex<double>(0.0, 0.0));
    for (std::size_t k = 0; k < seg; ++k) {
      bx[k] = w[k] * xs[start + k];
      by[k] = w[k] * ys[start + k];
    }
    fft.forward(bx);
    fft.forward(by);
    for (std::size_t k = 0; k < nbins; ++k) {
      s.gxx[k] += std::norm(bx[k]);
      s.gyy[k] += std::norm(by[k]);
      s.gxy[k] += std::conj(bx[k]) * by[k];
    }
    ++s.segments;
  }
  const double scale = 2.0 * dt_s / (2.0 * kPi * u * static_cast<double>(s.segments));
  s.freq_radps.resize(nbins);
  for (std::size_t k = 0; k < nbins; ++k) {
    // DC and Nyquist have no mirror image: one-sided factor 1 there.
    const double one_sided = (k == 0 || k + 1 == nbins) ? 0.5 : 1.0;
    s.gxx[k] *= scale * one_sided;
    s.gyy[k] *= scale * one_sided;
    s.gxy[k] *= scale * one_sided;
    s.freq_radps[k] = 2.0 * kPi * static_cast<double>(k) / (static_cast<double>(nfft) * dt_s);
  }
  return s;
}

FrequencyResponse frequency_response(const Spectra& s, const std::vector<double>& grid) {
  PHEAGLE_ASSERT(s.freq_radps.size() >= 2);
  check_grid(grid, s.freq_radps.back());
  const double dw = s.freq_radps[1];
  std::vector<double> gxx(grid.size()), gyy(grid.size());
  std::vector<std::complex<double>> gxy(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    gxx[i] = at(s.gxx, dw, grid[i]);
    gyy[i] = at(s.gyy, dw, grid[i]);
    gxy[i] = at(s.gxy, dw, grid[i]);
  }
  return from_densities(grid, std::move(gxx), std::move(gyy), std::move(gxy), s.segments);
}

FrequencyResponse estimate_frequency_response(const std::vector<double>& x,
                                              const std::vector<double>& y, double dt_s,
                                              const std::vector<double>& grid,
                                              const WelchOptions& options) {
  return frequency_response(welch_spectra(x, y, dt_s, options), grid);
}

FrequencyResponse composite_frequency_response(const std::vector<double>& x,
                                               const std::vector<double>& y, double dt_s,
                                               const std::vector<double>& grid,
                                               const std::vector<double>& windows_s,
                                               const WelchOptions& common) {
  if (windows_s.empty()) {
    throw InputError(SourcePlace{}, "composite window lengths", "at least one", "none");
  }
  const std::size_t n = grid.size();
  std::vector<double> gxx(n, 0.0), gyy(n, 0.0), wsum(n, 0.0);
  std::vector<std::complex<double>> gxy(n, {0.0, 0.0});
  double segments = 0.0;
  for (double win : windows_s) {
    WelchOptions options = common;
    options.window_s = win;
    const Spectra s = welch_spectra(x, y, dt_s, options);
    const FrequencyResponse r = frequency_response(s, grid);
    const double dw = s.freq_radps[1];
    for (std::size_t i = 0; i < n; ++i) {
      const double eps = std::max(r.random_error[i], 1e-6);
      const double weight = 1.0 / (eps * eps);
      gxx[i] += weight * r.gxx[i];
      gyy[i] += weight * r.gyy[i];
      gxy[i] += weight * at(s.gxy, dw, grid[i]);
      wsum[i] += weight;
    }
    segments = std::max(segments, static_cast<double>(s.segments));
  }
  for (std::size_t i = 0; i < n; ++i) {
    gxx[i] /= wsum[i];
    gyy[i] /= wsum[i];
    gxy[i] /= wsum[i];
  }
  return from_densities(grid, std::move(gxx), std::move(gyy), std::move(gxy), segments);
}

}  // namespace pheagle::analysis
