#pragma once
// Discrete Fourier transforms for the spectral estimates, through Debian's
// FFTW 3 (libfftw3-dev): a well-kept library instead of a hand-written
// radix-2 loop. Any length works (FFTW factors it); the Welch estimator still
// zero-pads to a power of two because those lengths are the fastest.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

namespace pheagle::analysis {

// Smallest power of two >= n (n >= 1).
std::size_t next_pow2(std::size_t n);

// A planned forward transform of one length, X_k = sum_n x_n exp(-2 pi i k n / N).
// Planning happens once in the constructor (FFTW's planner is not thread-safe,
// so it is serialised internally); forward() only copies and executes, and
// allocates nothing, so a Welch loop over many segments reuses one plan.
// One plan is one buffer: not for concurrent forward() calls.
class FftPlan {
 public:
  explicit FftPlan(std::size_t n);
  ~FftPlan();
  FftPlan(const FftPlan&) = delete;
  FftPlan& operator=(const FftPlan&) = delete;

  std::size_t size() const { return n_; }
  // Transforms x in place; x.size() must equal size() (a bug otherwise: asserted).
  void forward(std::span<std::complex<double>> x);

 private:
  std::size_t n_;
  void* buffer_;  // fftw_complex[n_], FFTW-aligned
  void* plan_;    // fftw_plan
};

// One-off forward transform in place (plans, runs, frees). N = x.size() >= 1.
void fft_inplace(std::vector<std::complex<double>>& x);

}  // namespace pheagle::analysis
