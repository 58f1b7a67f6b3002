#include "control/sum.h"

#include "control/control_params.h"

namespace pheagle {

SumBlock::SumBlock(std::string name, std::vector<double> signs, int size, const std::string& unit)
    : Block("sum", std::move(name)), signs_(std::move(signs)), n_(size),
      count_(static_cast<int>(signs_.size())) {
  PHEAGLE_ASSERT(count_ >= 1 && n_ >= 1);
  for (int i = 0; i < count_; ++i)
    u_.push_back(declare_input(indexed_name("u", i + 1), n_, unit, true,
                               signs_[static_cast<size_t>(i)] > 0 ? "added" : "subtracted"));
  y_ = declare_output("y", n_, unit, true, "signed sum of the inputs");
  declare_param("signs", signs_, "1", false, "+1 or -1 per input");
}

void SumBlock::calc_direct_outputs(const BlockContext& c) const {
  double* y = c.out(y_);
  // The common junction (two scalars, e.g. reference minus feedback) without
  // the loops: sums are the most numerous blocks in a control law.
  if (n_ == 1 && count_ == 2) {
    y[0] = signs_[0] * c.in(u_[0])[0] + signs_[1] * c.in(u_[1])[0];
    return;
  }
  {
    const double* u = c.in(u_[0]);
    const double s = signs_[0];
    for (int i = 0; i < n_; ++i) y[i] = s * u[i];
  }
  for (int k = 1; k < count_; ++k) {
    const double* u = c.in(u_[static_cast<size_t>(k)]);
    const double s = signs_[static_cast<size_t>(k)];
    for (int i = 0; i < n_; ++i) y[i] += s * u[i];
  }
}

BlockType sum_block_type() {
  return BlockType{
      "sum", "control", "summing junction: y = +/- u1 +/- u2 ...",
      "y = s1 u1 + s2 u2 + ... (s_i = +1 or -1 from `signs`)",
      "signs = \"+-\"\nsize = 2\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        std::vector<double> signs;
        if (!p.has("signs")) {
          signs = {1.0, 1.0};
        } else if (p.is_string("signs")) {
          const std::string text = p.string("signs");
          for (char ch : text) {
            if (ch == '+') signs.push_back(1.0);
            else if (ch == '-') signs.push_back(-1.0);
            else p.fail("signs", "only + and - characters (\"+-\")", "\"" + text + "\"");
          }
        } else {
          signs = p.numbers("signs");
          for (double s : signs)
            if (s != 1.0 && s != -1.0)
              p.fail("signs", "an array of +1 and -1", p.describe("signs"));
        }
        if (signs.empty()) p.fail("signs", "at least one sign", p.describe("signs"));
        return std::make_unique<SumBlock>(name, std::move(signs), read_size(p), read_unit(p));
      }};
}

}  // namespace pheagle
