#pragma once
// mux: concatenates inputs into one vector signal.
//
// @system mux
//   inputs u1..uN [sizes[i], unit] feedthrough
//   output y      [sum of sizes, unit] direct: y = [u1; u2; ...; uN]
// Parameters: sizes (array of positive integers, default [1, 1]); unit (text).
// No states.
#include <memory>
#include <string>
#include <vector>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class MuxBlock final : public Block {
 public:
  MuxBlock(std::string name, const std::vector<int>& sizes, const std::string& unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  std::vector<int> sizes_;
  std::vector<InputPort> u_;
  OutputPort y_;
};

// demux: splits a vector signal into pieces.
//
// @system demux
//   input  u       [sum of sizes, unit] feedthrough
//   outputs y1..yN [sizes[i], unit] direct: [y1; y2; ...; yN] = u
// Parameters: sizes (array of positive integers, default [1, 1]); unit (text).
// No states.
class DemuxBlock final : public Block {
 public:
  DemuxBlock(std::string name, const std::vector<int>& sizes, const std::string& unit);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  std::vector<int> sizes_;
  InputPort u_;
  std::vector<OutputPort> y_;
};

BlockType mux_block_type();
BlockType demux_block_type();

}  // namespace pheagle
