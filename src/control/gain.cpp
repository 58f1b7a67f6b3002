#include "control/gain.h"

#include "control/control_params.h"

namespace pheagle {

GainBlock::GainBlock(std::string name, double k, int size, const std::string& unit)
    : Block("gain", std::move(name)), rows_(size), cols_(size), scalar_(true) {
  declare_ports(unit);
  k_ = declare_param("k", k, "", true, "gain applied to every element");
}

GainBlock::GainBlock(std::string name, std::vector<double> k_row_major, int rows, int cols,
                     const std::string& unit)
    : Block("gain", std::move(name)), rows_(rows), cols_(cols), scalar_(false) {
  PHEAGLE_ASSERT(static_cast<int>(k_row_major.size()) == rows_ * cols_);
  declare_ports(unit);
  k_ = declare_param("k", std::move(k_row_major), "", true, "gain matrix, row-major (rows = y, cols = u)");
}

void GainBlock::declare_ports(const std::string& unit) {
  u_ = declare_input("u", cols_, unit, true, "input");
  y_ = declare_output("y", rows_, unit, true, "k times u");
}

void GainBlock::calc_direct_outputs(const BlockContext& ctx) const {
  const double* u = ctx.in(u_);
  double* y = ctx.out(y_);
  if (scalar_) {
    const double k = ctx.param(k_);
    for (int i = 0; i < rows_; ++i) y[i] = k * u[i];
    return;
  }
  const double* k = ctx.params(k_);
  for (int r = 0; r < rows_; ++r) {
    double s = 0;
    for (int c = 0; c < cols_; ++c) s += k[r * cols_ + c] * u[c];
    y[r] = s;
  }
}

BlockType gain_block_type() {
  return BlockType{
      "gain", "control", "y = k u: scalar or matrix gain (tunable)",
      "scalar k: y[i] = k u[i];  matrix K (m x n): y = K u",
      "k = [[1.0, 0.5], [0.0, 2.0]]\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string unit = read_unit(p);
        if (!p.is_array("k")) {
          const double k = p.number("k");
          return std::make_unique<GainBlock>(name, k, read_size(p), unit);
        }
        const Eigen::MatrixXd k = p.matrix("k");
        if (k.size() == 0) p.fail("k", "a number or a matrix as an array of rows", "[]");
        if (p.has("size") && read_size(p) != k.cols())
          p.fail("size", "the number of columns of k (" + std::to_string(k.cols()) + ")",
                 p.describe("size"));
        std::vector<double> rm(static_cast<size_t>(k.size()));
        for (Eigen::Index r = 0; r < k.rows(); ++r)
          for (Eigen::Index c = 0; c < k.cols(); ++c)
            rm[static_cast<size_t>(r * k.cols() + c)] = k(r, c);
        return std::make_unique<GainBlock>(name, std::move(rm), static_cast<int>(k.rows()),
                                           static_cast<int>(k.cols()), unit);
      }};
}

}  // namespace pheagle
