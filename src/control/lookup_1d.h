#pragma once
// lookup_1d: a 1-D table, linear between breakpoints (gain schedules, stick
// shaping curves), applied element-wise.
//
// @system lookup_1d
//   input  u [n, u_unit] feedthrough
//   output y [n, y_unit] direct: y = table(u), linear between breakpoints;
//            outside, held at the end value (clamp) or extended (extrapolate)
// Parameters:
//   breakpoints [N] strictly increasing (in u_unit), fixed.
//   table       [N] tunable: the value at each breakpoint (in y_unit).
//   outside     "clamp" (default) or "extrapolate".
//   u_unit, y_unit (text): units of input and output ("" = unchecked).
//   size: n, default 1.
// No states.
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class Lookup1dBlock final : public Block {
 public:
  Lookup1dBlock(std::string name, std::vector<double> breakpoints, std::vector<double> table,
                bool clamp, int size, const std::string& u_unit, const std::string& y_unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  std::vector<double> breakpoints_;  // fixed at load
  bool clamp_;
  int n_, np_;
  InputPort u_;
  OutputPort y_;
  Param table_;
};

BlockType lookup_1d_block_type();

// Shared by lookup_1d and lookup_2d: reads `key` as strictly increasing numbers.
std::vector<double> read_breakpoints(const Config& params, const std::string& key,
                                     const std::string& unit);

}  // namespace pheagle
