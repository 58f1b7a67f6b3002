#pragma once
// lookup_2d: a 2-D table, bilinear between breakpoints (e.g. a coefficient
// against alpha and Mach, a gain against speed and altitude).
//
// @system lookup_2d
//   input  u1 [1, u1_unit] feedthrough: the row argument
//   input  u2 [1, u2_unit] feedthrough: the column argument
//   output y  [1, y_unit]  direct: bilinear interpolation of table at (u1, u2);
//             outside, held at the edge (clamp) or extended (extrapolate)
// Parameters:
//   row_breakpoints [R], col_breakpoints [C]: strictly increasing, fixed.
//   table: R rows of C numbers (an array of rows), tunable; bare numbers in y_unit.
//   outside: "clamp" (default) or "extrapolate".
//   u1_unit, u2_unit, y_unit (text).
// No states.
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class Lookup2dBlock final : public Block {
 public:
  // table_row_major: rows = row_breakpoints.size(), cols = col_breakpoints.size().
  Lookup2dBlock(std::string name, std::vector<double> row_breakpoints,
                std::vector<double> col_breakpoints, std::vector<double> table_row_major,
                bool clamp, const std::string& u1_unit, const std::string& u2_unit,
                const std::string& y_unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  std::vector<double> rows_, cols_;  // fixed at load
  bool clamp_;
  InputPort u1_, u2_;
  OutputPort y_;
  Param table_;
};

BlockType lookup_2d_block_type();

}  // namespace pheagle
