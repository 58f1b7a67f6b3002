#pragma once
// switch: picks one of two inputs by a control signal.
//
// @system switch
//   input  u1      [n, unit] feedthrough: passed when control >= threshold
//   input  u2      [n, unit] feedthrough: passed otherwise
//   input  control [1]       feedthrough
//   output y       [n, unit] direct: y = control >= threshold ? u1 : u2
// Parameters:
//   threshold tunable, default 0.5 (so a 0/1 flag switches).
//   size: n, default 1.   unit (text): the unit of u1, u2 and y.
// No states.
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class SwitchBlock final : public Block {
 public:
  SwitchBlock(std::string name, double threshold, int size, const std::string& unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  int n_;
  InputPort u1_, u2_, control_;
  OutputPort y_;
  Param threshold_;
};

BlockType switch_block_type();

}  // namespace pheagle
