#include "control/dead_band.h"

#include "control/control_params.h"

namespace pheagle {

DeadBandBlock::DeadBandBlock(std::string name, double start, double end, int size,
                             const std::string& unit)
    : Block("dead_band", std::move(name)), n_(size) {
  u_ = declare_input("u", n_, unit, true, "input");
  y_ = declare_output("y", n_, unit, true, "u with the zone [start, end] removed");
  start_ = declare_param("start", start, unit, true, "lower edge of the dead zone");
  end_ = declare_param("end", end, unit, true, "upper edge of the dead zone");
}

void DeadBandBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(u_);
  double* y = c.out(y_);
  const double start = c.param(start_), end = c.param(end_);
  for (int i = 0; i < n_; ++i) y[i] = dead_band(u[i], start, end);
}

BlockType dead_band_block_type() {
  return BlockType{
      "dead_band", "control", "dead zone: 0 inside [start, end], u - edge outside",
      "y = u - end (u > end); 0 (start <= u <= end); u - start (u < start)",
      "width = \"2 deg\"\nunit = \"rad\"\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        double start = 0, end = 0;
        if (p.has("width")) {
          if (p.has("start") || p.has("end"))
            p.fail("width", "either width or start/end, not both", p.describe("width"));
          const double w = p.number("width", unit);
          if (!(w >= 0)) p.fail("width", "a width of zero or more", p.describe("width"));
          start = -0.5 * w;
          end = 0.5 * w;
        } else {
          if (!p.has("start") || !p.has("end"))
            p.fail(p.has("start") ? "end" : "start", "width, or both start and end", "nothing");
          start = p.number("start", unit);
          end = p.number("end", unit);
          if (!(start <= end))
            p.fail("end", "an end not below start (" + p.describe("start") + ")", p.describe("end"));
        }
        return std::make_unique<DeadBandBlock>(name, start, end, read_size(p), unit);
      }};
}

}  // namespace pheagle
