#pragma once
// rate_limit: limits how fast the output may change (an actuator rate limit).
//
// @system rate_limit
//   input  u [n, unit] feedthrough
//   output y [n, unit] direct: y = clamp(u, y_prev - falling h, y_prev + rising h)
// Discrete state (per element): y_prev [unit], the output at the previous
// sample; y_prev_next = y. h = base step x `every` (the sample period).
// Parameters (tunable):
//   rate: a symmetric limit per second (> 0), or rising and falling (both
//         magnitudes > 0, per second), in `unit`/s ("60 deg/s" with unit = "rad").
//   initial: y_prev at start (a number or one per element), default 0.
//   size: n, default 1.   unit (text): the unit of u and y.
//
// Why discrete: the limit is on the change per sample, so the slope is exact
// (rate x h every step, never more) whatever the solver, and the output
// joins the input with no overshoot or lag once it catches up. A continuous
// first-order follower would need a very fast (stiff) pole to track closely,
// would approach the input only asymptotically and would bend its slope
// with the solver's stages. Inside a step the output holds y_prev's bounds
// and follows the stage's input within them.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

// One sample of a rate limiter: u limited to [y_prev - down, y_prev + up].
inline double rate_limit_step(double u, double y_prev, double up, double down) {
  return std::min(std::max(u, y_prev - down), y_prev + up);
}

class RateLimitBlock final : public Block {
 public:
  RateLimitBlock(std::string name, double rising, double falling, std::vector<double> initial,
                 const std::string& unit);
  void prepare(double base_dt_s) override;
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;
  void on_params_changed(const BlockContext& c) const override;

 private:
  int n_;
  InputPort u_;
  OutputPort y_;
  Param rising_, falling_, initial_;
  CacheSlot step_;              // largest change per sample: up, down
  double h_ = 0;                // sample period
};

BlockType rate_limit_block_type();

}  // namespace pheagle
