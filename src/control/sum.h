#pragma once
// sum: y = sum_i s_i u_i, with signs s_i = +1 or -1 (a summing junction).
//
// @system sum
//   inputs u1..uN [n, unit] feedthrough (N = number of signs)
//   output y      [n, unit] direct: y = s1 u1 + s2 u2 + ... + sN uN
// Parameters:
//   signs: a string of + and - ("+-") or an array of +1/-1 ([1, -1]); default "++".
//   size:  n, default 1.   unit (text): the unit of every port.
// No states.
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class SumBlock final : public Block {
 public:
  SumBlock(std::string name, std::vector<double> signs, int size, const std::string& unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  std::vector<double> signs_;  // fixed at load
  int n_, count_;
  std::vector<InputPort> u_;
  OutputPort y_;
};

BlockType sum_block_type();

}  // namespace pheagle
