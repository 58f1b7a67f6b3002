#pragma once
// The inputs of a subsystem, seen from inside: one port per subsystem input,
// copied through (direct feedthrough, each output from its own input only,
// so a loop through two different ports of a subsystem is no algebraic
// loop), so the blocks inside wire to "in.NAME" and the outer diagram wires
// to the subsystem's inputs. Outputs need no block: they are aliases of
// inner signals (DiagramBuilder::alias).
#include <string>
#include <vector>

#include "sim/block.h"

namespace pheagle {

struct SubsystemPort {
  std::string name;
  int size = 1;
  std::string unit;
};

class SubsystemInputs final : public Block {
 public:
  SubsystemInputs(std::string name, const std::vector<SubsystemPort>& ports);
  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  struct Through {
    InputPort in;
    OutputPort out;
    int size;
  };
  std::vector<Through> ports_;
};

}  // namespace pheagle
