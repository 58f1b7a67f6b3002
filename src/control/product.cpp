#include "control/product.h"

#include "control/control_params.h"

namespace pheagle {

ProductBlock::ProductBlock(std::string name, std::vector<double> divide, int size)
    : Block("product", std::move(name)), divide_(std::move(divide)), n_(size),
      count_(static_cast<int>(divide_.size())) {
  PHEAGLE_ASSERT(count_ >= 1 && n_ >= 1 && divide_[0] == 0.0);
  for (int i = 0; i < count_; ++i)
    u_.push_back(declare_input(indexed_name("u", i + 1), n_, "", true,
                               divide_[static_cast<size_t>(i)] != 0.0 ? "divisor" : "factor"));
  y_ = declare_output("y", n_, "", true, "element-wise product/quotient of the inputs");
  declare_param("divide", divide_, "1", false, "1 where the input divides");
}

void ProductBlock::calc_direct_outputs(const BlockContext& c) const {
  double* y = c.out(y_);
  const double* u0 = c.in(u_[0]);
  for (int i = 0; i < n_; ++i) y[i] = u0[i];
  for (int k = 1; k < count_; ++k) {
    const double* u = c.in(u_[static_cast<size_t>(k)]);
    if (divide_[static_cast<size_t>(k)] != 0.0)
      for (int i = 0; i < n_; ++i) y[i] /= u[i];
    else
      for (int i = 0; i < n_; ++i) y[i] *= u[i];
  }
}

BlockType product_block_type() {
  return BlockType{
      "product", "control", "element-wise product or quotient of inputs",
      "y = u1 op2 u2 op3 u3 ... with op = * or / from `ops`",
      "ops = \"**/\"\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string ops = p.string("ops", "**");
        std::vector<double> divide;
        for (char ch : ops) {
          if (ch == '*') divide.push_back(0.0);
          else if (ch == '/') divide.push_back(1.0);
          else p.fail("ops", "only * and / characters (\"**\", \"*/\")", "\"" + ops + "\"");
        }
        if (divide.empty()) p.fail("ops", "at least one operation", "\"\"");
        if (divide[0] != 0.0)
          p.fail("ops", "a first operation of * (the first input is the numerator)",
                 "\"" + ops + "\"");
        return std::make_unique<ProductBlock>(name, std::move(divide), read_size(p));
      }};
}

}  // namespace pheagle
