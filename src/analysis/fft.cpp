#include "analysis/fft.h"

#include <algorithm>
#include <cstring>
#include <mutex>

#include <fftw3.h>

#include "sim/input_error.h"

namespace pheagle::analysis {
namespace {

// FFTW's planner (and fftw_destroy_plan) touch global tables; only
// fftw_execute is thread-safe. One lock keeps analyses on several threads safe.
std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

std::size_t next_pow2(std::size_t n) {
  std::size_t p = 1;
  while (p < n) p <<= 1U;
  return p;
}

FftPlan::FftPlan(std::size_t n) : n_(n) {
  PHEAGLE_ASSERT(n > 0);
  const std::lock_guard<std::mutex> lock(planner_mutex());
  auto* buf = static_cast<fftw_complex*>(fftw_malloc(sizeof(fftw_complex) * n));
  PHEAGLE_ASSERT(buf != nullptr);
  // FFTW_ESTIMATE: plans in microseconds without timing trial runs (and
  // without overwriting the buffer); a spectral estimate runs a plan only
  // tens of times, so measuring plans would cost more than it saves.
  fftw_plan plan = fftw_plan_dft_1d(static_cast<int>(n), buf, buf, FFTW_FORWARD, FFTW_ESTIMATE);
  PHEAGLE_ASSERT(plan != nullptr);
  buffer_ = buf;
  plan_ = plan;
}

FftPlan::~FftPlan() {
  const std::lock_guard<std::mutex> lock(planner_mutex());
  fftw_destroy_plan(static_cast<fftw_plan>(plan_));
  fftw_free(buffer_);
}

void FftPlan::forward(std::span<std::complex<double>> x) {
  PHEAGLE_ASSERT(x.size() == n_);
  // std::complex<double> and fftw_complex share a layout (double[2]), which
  // FFTW documents; copying through the plan's aligned buffer keeps the SIMD
  // code paths FFTW chose at planning time valid for any caller's storage.
  auto* buf = static_cast<fftw_complex*>(buffer_);
  std::memcpy(buf, x.data(), sizeof(fftw_complex) * n_);
  fftw_execute(static_cast<fftw_plan>(plan_));
  std::memcpy(static_cast<void*>(x.data()), buf, sizeof(fftw_complex) * n_);
}

void fft_inplace(std::vector<std::complex<double>>& x) {
  FftPlan plan(x.size());
  plan.forward(x);
}

}  // namespace pheagle::analysis
