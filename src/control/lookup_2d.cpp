#include "control/lookup_2d.h"

#include "control/control_params.h"
#include "control/interpolation.h"
#include "control/lookup_1d.h"

namespace pheagle {

Lookup2dBlock::Lookup2dBlock(std::string name, std::vector<double> row_breakpoints,
                             std::vector<double> col_breakpoints,
                             std::vector<double> table_row_major, bool clamp,
                             const std::string& u1_unit, const std::string& u2_unit,
                             const std::string& y_unit)
    : Block("lookup_2d", std::move(name)), rows_(std::move(row_breakpoints)),
      cols_(std::move(col_breakpoints)), clamp_(clamp) {
  PHEAGLE_ASSERT(!rows_.empty() && !cols_.empty() && table_row_major.size() == rows_.size() * cols_.size());
  u1_ = declare_input("u1", 1, u1_unit, true, "row argument");
  u2_ = declare_input("u2", 1, u2_unit, true, "column argument");
  y_ = declare_output("y", 1, y_unit, true, "interpolated table value");
  declare_param("row_breakpoints", rows_, u1_unit, false, "strictly increasing row arguments");
  declare_param("col_breakpoints", cols_, u2_unit, false, "strictly increasing column arguments");
  table_ = declare_param("table", std::move(table_row_major), y_unit, true, "values, row-major");
  declare_param("clamp", clamp ? 1.0 : 0.0, "", false, "1: hold edge values outside; 0: extrapolate");
}

void Lookup2dBlock::calc_direct_outputs(const BlockContext& c) const {
  c.out(y_)[0] = interpolate_2d(rows_.data(), static_cast<int>(rows_.size()), cols_.data(),
                                static_cast<int>(cols_.size()), c.params(table_), c.in(u1_)[0], c.in(u2_)[0],
                                clamp_);
}

BlockType lookup_2d_block_type() {
  return BlockType{
      "lookup_2d", "control", "2-D table, bilinear between breakpoints",
      "y = bilinear interpolation of table[r][c] at (u1 on row_breakpoints, u2 on col_breakpoints)",
      "row_breakpoints = [0.0, 1.0]\ncol_breakpoints = [0.0, 10.0, 20.0]\n"
      "table = [[0.0, 1.0, 2.0], [10.0, 11.0, 12.0]]\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        const std::string u1_unit = read_unit(p, "u1_unit");
        const std::string u2_unit = read_unit(p, "u2_unit");
        const std::string y_unit = read_unit(p, "y_unit");
        std::vector<double> rb = read_breakpoints(p, "row_breakpoints", u1_unit);
        std::vector<double> cb = read_breakpoints(p, "col_breakpoints", u2_unit);
        const Eigen::MatrixXd t = p.matrix("table");
        if (static_cast<size_t>(t.rows()) != rb.size() || static_cast<size_t>(t.cols()) != cb.size())
          p.fail("table",
                 std::to_string(rb.size()) + " rows of " + std::to_string(cb.size()) +
                     " values (rows follow row_breakpoints)",
                 std::to_string(t.rows()) + " x " + std::to_string(t.cols()));
        std::vector<double> rm(static_cast<size_t>(t.size()));
        for (Eigen::Index r = 0; r < t.rows(); ++r)
          for (Eigen::Index c = 0; c < t.cols(); ++c)
            rm[static_cast<size_t>(r * t.cols() + c)] = t(r, c);
        const bool clamp = p.choice("outside", {"clamp", "extrapolate"}, "clamp") == "clamp";
        return std::make_unique<Lookup2dBlock>(name, std::move(rb), std::move(cb), std::move(rm),
                                               clamp, u1_unit, u2_unit, y_unit);
      }};
}

}  // namespace pheagle
