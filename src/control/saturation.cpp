#include "control/saturation.h"

#include "control/control_params.h"

namespace pheagle {

SaturationBlock::SaturationBlock(std::string name, std::vector<double> lower,
                                 std::vector<double> upper, const std::string& unit)
    : Block("saturation", std::move(name)), n_(static_cast<int>(lower.size())) {
  PHEAGLE_ASSERT(n_ >= 1 && upper.size() == lower.size());
  u_ = declare_input("u", n_, unit, true, "input");
  y_ = declare_output("y", n_, unit, true, "u clamped to [min, max]");
  lower_ = declare_param("min", std::move(lower), unit, true, "lower limit");
  upper_ = declare_param("max", std::move(upper), unit, true, "upper limit");
}

// A live change that crosses the limits (min > max) makes y = max: min() is
// applied last, so the output is still bounded by the upper limit.
void SaturationBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(u_);
  double* y = c.out(y_);
  const double* lo = c.params(lower_);
  const double* hi = c.params(upper_);
  for (int i = 0; i < n_; ++i) y[i] = saturate(u[i], lo[i], hi[i]);
}

BlockType saturation_block_type() {
  return BlockType{
      "saturation", "control", "clamp to [min, max] (position limit)",
      "y = min(max(u, min), max)",
      "min = \"-25 deg\"\nmax = \"20 deg\"\nunit = \"rad\"\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        const int n = read_size(p);
        if (!p.has("min")) p.fail("min", "a lower limit", "nothing");
        if (!p.has("max")) p.fail("max", "an upper limit", "nothing");
        std::vector<double> lo = read_broadcast(p, "min", n, 0.0, unit);
        std::vector<double> hi = read_broadcast(p, "max", n, 0.0, unit);
        for (size_t i = 0; i < lo.size(); ++i)
          if (!(lo[i] <= hi[i]))
            p.fail("max", "an upper limit not below min (" + std::to_string(lo[i]) + ")",
                   p.describe("max"));
        return std::make_unique<SaturationBlock>(name, std::move(lo), std::move(hi), unit);
      }};
}

}  // namespace pheagle
