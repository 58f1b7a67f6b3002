#include "control/switch.h"

#include <algorithm>

#include "control/control_params.h"

namespace pheagle {

SwitchBlock::SwitchBlock(std::string name, double threshold, int size, const std::string& unit)
    : Block("switch", std::move(name)), n_(size) {
  u1_ = declare_input("u1", n_, unit, true, "passed when control >= threshold");
  u2_ = declare_input("u2", n_, unit, true, "passed when control < threshold");
  control_ = declare_input("control", 1, "", true, "selects u1 (>= threshold) or u2");
  y_ = declare_output("y", n_, unit, true, "the selected input");
  threshold_ = declare_param("threshold", threshold, "", true, "control level that selects u1");
}

void SwitchBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(c.in(control_)[0] >= c.param(threshold_) ? u1_ : u2_);
  std::copy(u, u + n_, c.out(y_));
}

BlockType switch_block_type() {
  return BlockType{
      "switch", "control", "y = u1 when control >= threshold, else u2",
      "y = control >= threshold ? u1 : u2",
      "threshold = 0.5\nsize = 1\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        return std::make_unique<SwitchBlock>(name, p.number("threshold", 0.5), read_size(p),
                                             read_unit(p));
      }};
}

}  // namespace pheagle
