#pragma once
// washout: high-pass tau s / (tau s + 1): passes changes, removes the steady
// part (yaw-damper washout, motion-cue washout).
//
// @system washout
//   input  u [n, unit] feedthrough (through the filter's D = 1)
//   output y [n, unit] direct
// State per element x (the low-passed input): x' = (u - x) / tau;  y = u - x.
// Parameters:
//   tau_s tunable (at least dt/2, also when changed live).   initial: x at start, i.e. the input level already
//   "washed out" (one or n values), default 0.   size: n.   unit (text).
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class WashoutBlock final : public Block {
 public:
  WashoutBlock(std::string name, double tau_s, std::vector<double> initial, const std::string& unit);
  void prepare(double base_dt_s) override;
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_derivatives(const BlockContext& c, double* xdot) const override;
  void on_params_changed(const BlockContext& c) const override;

 private:
  int n_;
  InputPort u_;
  OutputPort y_;
  Param tau_, initial_;
  CacheSlot inv_tau_;
  double tau_floor_s_ = 1e-9;  // half the base step once prepared
};

BlockType washout_block_type();

}  // namespace pheagle
