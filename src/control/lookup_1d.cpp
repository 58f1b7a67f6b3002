#include "control/lookup_1d.h"

#include "control/control_params.h"
#include "control/interpolation.h"

namespace pheagle {

Lookup1dBlock::Lookup1dBlock(std::string name, std::vector<double> breakpoints,
                             std::vector<double> table, bool clamp, int size,
                             const std::string& u_unit, const std::string& y_unit)
    : Block("lookup_1d", std::move(name)), breakpoints_(std::move(breakpoints)), clamp_(clamp),
      n_(size), np_(static_cast<int>(table.size())) {
  PHEAGLE_ASSERT(!breakpoints_.empty() && breakpoints_.size() == table.size());
  u_ = declare_input("u", n_, u_unit, true, "look-up argument");
  y_ = declare_output("y", n_, y_unit, true, "interpolated table value");
  declare_param("breakpoints", breakpoints_, u_unit, false, "strictly increasing arguments");
  table_ = declare_param("table", std::move(table), y_unit, true, "value at each breakpoint");
  declare_param("clamp", clamp ? 1.0 : 0.0, "", false, "1: hold end values outside; 0: extrapolate");
}

void Lookup1dBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(u_);
  double* y = c.out(y_);
  for (int i = 0; i < n_; ++i) y[i] = interpolate_1d(breakpoints_.data(), c.params(table_), np_, u[i], clamp_);
}

std::vector<double> read_breakpoints(const Config& p, const std::string& key,
                                     const std::string& unit) {
  std::vector<double> b = read_numbers(p, key, unit);
  if (b.empty()) p.fail(key, "at least one breakpoint", "[]");
  for (size_t i = 1; i < b.size(); ++i)
    if (!(b[i] > b[i - 1]))
      p.fail(key, "strictly increasing breakpoints (entry " + std::to_string(i + 1) +
                      " is not above entry " + std::to_string(i) + ")",
             p.describe(key));
  return b;
}

BlockType lookup_1d_block_type() {
  return BlockType{
      "lookup_1d", "control", "1-D table, linear between breakpoints, clamp or extrapolate",
      "y = table[i] + (u - b[i]) (table[i+1] - table[i]) / (b[i+1] - b[i]),  b[i] <= u <= b[i+1]",
      "breakpoints = [-1.0, 0.0, 1.0]\ntable = [-0.5, 0.0, 1.0]\noutside = \"clamp\"\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string u_unit = read_unit(p, "u_unit");
        const std::string y_unit = read_unit(p, "y_unit");
        std::vector<double> b = read_breakpoints(p, "breakpoints", u_unit);
        std::vector<double> t = read_numbers(p, "table", y_unit);
        if (t.size() != b.size())
          p.fail("table", std::to_string(b.size()) + " values (one per breakpoint)",
                 std::to_string(t.size()) + " values");
        const bool clamp = p.choice("outside", {"clamp", "extrapolate"}, "clamp") == "clamp";
        return std::make_unique<Lookup1dBlock>(name, std::move(b), std::move(t), clamp,
                                               read_size(p), u_unit, y_unit);
      }};
}

}  // namespace pheagle
