#pragma once
// gain: y = k u, with k a scalar (element-wise, any width) or a matrix.
//
// @system gain
//   input  u [n, unit] feedthrough
//   output y [m, unit] direct: y = k u (scalar k: m = n; matrix K (m x n): y = K u)
// Parameters:
//   k    tunable: a number, or a matrix as an array of rows [[..], [..]].
//   size (scalar k only): n, default 1.
//   unit (text): the unit u and y declare ("" = unchecked).
// No states.
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class GainBlock final : public Block {
 public:
  // Scalar gain on `size` elements.
  GainBlock(std::string name, double k, int size, const std::string& unit);
  // Matrix gain, row-major k_rows x k_cols.
  GainBlock(std::string name, std::vector<double> k_row_major, int rows, int cols,
            const std::string& unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  void declare_ports(const std::string& unit);
  int rows_, cols_;
  bool scalar_;
  InputPort u_;
  OutputPort y_;
  Param k_;
};

BlockType gain_block_type();

}  // namespace pheagle
