#include "control/unit_delay.h"

#include <algorithm>

#include "control/control_params.h"

namespace pheagle {

UnitDelayBlock::UnitDelayBlock(std::string name, std::vector<double> initial,
                               const std::string& unit)
    : Block("unit_delay", std::move(name)), n_(static_cast<int>(initial.size())) {
  PHEAGLE_ASSERT(n_ >= 1);
  u_ = declare_input("u", n_, unit, false, "input, sampled at each update");
  y_ = declare_output("y", n_, unit, false, "the input one sample ago");
  for (int i = 0; i < n_; ++i)
    declare_discrete_state(element_name("x", i, n_), unit);
  initial_ = declare_param("initial", std::move(initial), unit, false, "output during the first sample");
}

void UnitDelayBlock::initialize(const BlockContext& c, double*, double* xd) const {
  std::copy(c.params(initial_), c.params(initial_) + n_, xd);
}

void UnitDelayBlock::calc_state_outputs(const BlockContext& c) const {
  std::copy(c.xd(), c.xd() + n_, c.out(y_));
}

void UnitDelayBlock::calc_update(const BlockContext& c, double* xd_next) const {
  const double* u = c.in(u_);
  std::copy(u, u + n_, xd_next);
}

BlockType unit_delay_block_type() {
  return BlockType{
      "unit_delay", "control", "one-sample delay z^-1 (breaks algebraic loops)",
      "y_k = x_k;  x_{k+1} = u_k;  x_0 = initial",
      "initial = 2.153\nunit = \"ft\"\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        int n = read_size(p);
        if (!p.has("size") && p.is_array("initial")) n = static_cast<int>(read_numbers(p, "initial", unit).size());
        if (n < 1) p.fail("initial", "at least one value", p.describe("initial"));
        return std::make_unique<UnitDelayBlock>(name, read_broadcast(p, "initial", n, 0.0, unit),
                                                unit);
      }};
}

}  // namespace pheagle
