#pragma once
// saturation: clamps each element to [min, max].
//
// @system saturation
//   input  u [n, unit] feedthrough
//   output y [n, unit] direct: y = min(max(u, lower), upper)
// Parameters (tunable, in `unit`, e.g. "-25 deg" with unit = "rad"):
//   min, max: a number or one per element; min <= max.
//   size: n, default 1.   unit (text): the unit of u, y, min and max.
// No states.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

inline double saturate(double u, double lower, double upper) {
  return std::min(std::max(u, lower), upper);
}

class SaturationBlock final : public Block {
 public:
  SaturationBlock(std::string name, std::vector<double> lower, std::vector<double> upper,
                  const std::string& unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  int n_;
  InputPort u_;
  OutputPort y_;
  Param lower_, upper_;
};

BlockType saturation_block_type();

}  // namespace pheagle
