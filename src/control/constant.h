#pragma once
// constant: a fixed (but tunable) value, scalar or vector.
//
// @system constant
//   output y [n, unit]: y = value (a state output: no inputs)
// Parameters:
//   value [n, unit] tunable: the output; its length sets n. It adds exactly
//     to y, so it is the block's perturbation parameter (linearization and
//     trim move the signal through it).
//   unit  (text): the unit y declares ("" = unchecked).
// No states.
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class ConstantBlock final : public Block {
 public:
  ConstantBlock(std::string name, std::vector<double> value, const std::string& unit);
  void calc_state_outputs(const BlockContext& c) const override;

 private:
  int n_;
  OutputPort y_;
  Param value_;
};

BlockType constant_block_type();

}  // namespace pheagle
