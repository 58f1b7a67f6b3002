#pragma once
// transport_delay: y(t) = u(t - T), exact at the sample instants for any T
// up to max_delay_s; the delay can change while flying (the thesis's
// handling-qualities variable, Refs. 16 and 19-24: delay in the pitch channel).
//
// @system transport_delay
//   input  u [n, unit]  feedthrough only when the delay may be below one
//                       sample (delay_s < h at load); otherwise not, so the
//                       block also breaks algebraic loops
//   output y [n, unit]  y_k = (1 - f) u_{k-m} + f u_{k-m-1},  T = (m + f) h,
//                       m integer, 0 <= f < 1; u_k is the input at step k
//                       (the current input when m = 0)
// Discrete states: the last K samples of u per element, newest first,
// K = ceil(max_delay_s / dt) (at least 1; "u_past[j]" = u_{k-1-j}): with the
// current input that is every sample the longest delay can touch. All start
// at `initial`; being states, snapshots and reset copy the whole history.
// Parameters:
//   delay_s     tunable: T (s or "120 ms"); clamped live to [h, max_delay_s]
//               when not feedthrough, [0, max_delay_s] when it is.
//   max_delay_s the longest delay the buffer holds, default delay_s.
//   initial     the output until T has elapsed, default 0 (one or n values).
//   size: n, default 1.   unit (text).
//
// What "exact" means at a fixed step: the block records the input at every
// sample (the base step h, or `every` base steps) and returns, at each
// sample, the input recorded T earlier. When T is a whole number of samples
// the output at step k is bit for bit the input of step k - T/h (a delay of
// 100 ms at dt 10 ms returns u(t - 0.1) exactly); it is not a rational
// (Pade) approximation and adds no dynamics. When T falls between samples,
// the output interpolates linearly between the two recorded samples that
// bracket t - T: the error is at most h^2/8 max|u''|, and zero for inputs
// linear over a sample. Between samples (the solver's minor stages) the
// output holds its sample value, like every discrete signal; with m = 0 the
// output follows the current input (the feedthrough case).
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

// The split of a delay into whole samples m and a fraction f (T = (m + f) h).
// Delays within 1e-9 samples of a whole number are taken as whole, so
// 0.1 s / 0.01 s is 10 samples despite rounding.
struct DelayTap {
  int whole = 0;
  double fraction = 0;
};
DelayTap split_delay(double delay_s, double sample_s);
// Samples the buffer holds for delays up to max_delay_s: ceil(T / h), at least 1.
int samples_for(double max_delay_s, double sample_s);

class TransportDelayBlock final : public Block {
 public:
  // dt_s: the base step the buffer is sized for (the loader's LoadContext::dt_s).
  TransportDelayBlock(std::string name, double delay_s, double max_delay_s,
                      std::vector<double> initial, double dt_s, const std::string& unit);
  void prepare(double base_dt_s) override;
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_state_outputs(const BlockContext& c) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;
  void on_params_changed(const BlockContext& c) const override;

  bool feedthrough() const { return feedthrough_; }
  int buffer_samples() const { return samples_; }

 private:
  void compute(const BlockContext& c, const double* now, const double* past) const;

  double max_delay_s_;
  int n_;
  int samples_;        // K: samples held per element
  bool feedthrough_;
  double h_ = 0;       // sample period
  InputPort u_;
  OutputPort y_;
  Param delay_, initial_;
  CacheSlot tap_;      // the delay in samples: whole, fraction
};

BlockType transport_delay_block_type();

}  // namespace pheagle
