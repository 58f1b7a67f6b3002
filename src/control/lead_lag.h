#pragma once
// lead_lag: k (t1 s + 1) / (t2 s + 1), a lead (t1 > t2) or lag (t1 < t2)
// compensator.
//
// @system lead_lag
//   input  u [n, unit] feedthrough (through D = k t1/t2)
//   output y [n, unit] direct
// State per element x (u low-passed by t2):
//   x' = (u - x) / t2;   y = k [ (t1/t2) u + (1 - t1/t2) x ]
// (so Y/U = k [t1/t2 + (1 - t1/t2)/(t2 s + 1)] = k (t1 s + 1)/(t2 s + 1)).
// Parameters (tunable): k (default 1), t1_s (>= 0), t2_s (at least dt/2, also live).
//   initial: x at start (the steady input level), default 0.
//   size: n.   unit (text).
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class LeadLagBlock final : public Block {
 public:
  LeadLagBlock(std::string name, double k, double t1_s, double t2_s, std::vector<double> initial,
               const std::string& unit);
  void prepare(double base_dt_s) override;
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void on_params_changed(const BlockContext& c) const override;

 private:
  int n_;
  InputPort u_;
  OutputPort y_;
  Param k_, t1_, t2_, initial_;
  CacheSlot derived_;                  // y = d u + c x, x' = (u - x) / t2
  enum { kD, kC, kInvT2 };
  double t2_floor_s_ = 1e-9;           // half the base step once prepared
};

BlockType lead_lag_block_type();

}  // namespace pheagle
