#pragma once
// dead_band: zero output inside [start, end], offset linear outside (a
// stick dead zone that keeps the output continuous).
//
// @system dead_band
//   input  u [n, unit] feedthrough
//   output y [n, unit] direct:
//            y = u - end    for u > end
//            y = 0          for start <= u <= end
//            y = u - start  for u < start
// Parameters (tunable, in `unit`):
//   start, end: the zone, start <= end; or width: a zone centred on zero
//   (start = -width/2, end = width/2).
//   size: n, default 1.   unit (text): the unit of u, y and the zone.
// No states.
#include <memory>
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

inline double dead_band(double u, double start, double end) {
  if (u > end) return u - end;
  if (u < start) return u - start;
  return 0.0;
}

class DeadBandBlock final : public Block {
 public:
  DeadBandBlock(std::string name, double start, double end, int size, const std::string& unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  int n_;
  InputPort u_;
  OutputPort y_;
  Param start_, end_;
};

BlockType dead_band_block_type();

}  // namespace pheagle
