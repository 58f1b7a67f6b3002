#pragma once
// product: element-wise product (and quotient) of its inputs.
//
// @system product
//   inputs u1..uN [n] feedthrough (N = length of `ops`)
//   output y      [n] direct: y = u1 op2 u2 op3 ... (op = * or /; the first
//                 input is always a factor, so "*/" means y = u1 / u2)
// Parameters:
//   ops:  a string of * and /, one per input, default "**".
//   size: n, default 1.
// Units are never declared: a product changes the unit.
// No states. Division by zero gives +/-Inf or NaN, which the simulation's
// numeric guard catches (a hook may not throw).
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class ProductBlock final : public Block {
 public:
  // divide[i]: input i divides instead of multiplies (divide[0] must be false).
  ProductBlock(std::string name, std::vector<double> divide, int size);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  std::vector<double> divide_;  // fixed at load
  int n_, count_;
  std::vector<InputPort> u_;
  OutputPort y_;
};

BlockType product_block_type();

}  // namespace pheagle
