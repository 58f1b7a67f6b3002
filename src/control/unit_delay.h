#pragma once
// unit_delay: the output is the input of the previous sample (z^-1). It is
// what breaks an algebraic loop: its output never reads its input.
//
// @system unit_delay
//   input  u [n, unit] (NOT feedthrough)
//   output y [n, unit] state output: y_k = x_k
// Discrete state x [n, unit]: x_{k+1} = u_k, x_0 = initial. With `every = N`
// the sample period is N base steps (the loader's multi-rate key).
// Parameters:
//   initial: a number or one per element, default 0.
//   size: n (default 1, or the length of initial).   unit (text).
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class UnitDelayBlock final : public Block {
 public:
  UnitDelayBlock(std::string name, std::vector<double> initial, const std::string& unit);
  void initialize(const BlockContext& c, double* x, double* xd) const override;
  void calc_state_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;

 private:
  int n_;
  InputPort u_;
  OutputPort y_;
  Param initial_;
};

BlockType unit_delay_block_type();

}  // namespace pheagle
