#include "control/mux.h"

#include <algorithm>
#include <numeric>

#include "control/control_params.h"

namespace pheagle {

namespace {
std::vector<double> as_doubles(const std::vector<int>& v) { return {v.begin(), v.end()}; }

std::vector<int> read_sizes(const Config& p) {
  if (!p.has("sizes")) return {1, 1};
  const std::vector<double> s = p.numbers("sizes");
  if (s.empty()) p.fail("sizes", "a non-empty array of signal widths", "[]");
  std::vector<int> out;
  for (double v : s) {
    if (!(v >= 1) || v != static_cast<double>(static_cast<int>(v)))
      p.fail("sizes", "positive whole numbers (signal widths)", p.describe("sizes"));
    out.push_back(static_cast<int>(v));
  }
  return out;
}
}  // namespace

MuxBlock::MuxBlock(std::string name, const std::vector<int>& sizes, const std::string& unit)
    : Block("mux", std::move(name)), sizes_(sizes) {
  PHEAGLE_ASSERT(!sizes.empty());
  for (size_t i = 0; i < sizes.size(); ++i)
    u_.push_back(declare_input(indexed_name("u", static_cast<int>(i) + 1), sizes[i], unit, true,
                               indexed_name("piece ", static_cast<int>(i) + 1)));
  y_ = declare_output("y", std::accumulate(sizes.begin(), sizes.end(), 0), unit, true,
                      "the inputs one after another");
  declare_param("sizes", as_doubles(sizes), "", false, "width of each input");
}

void MuxBlock::calc_direct_outputs(const BlockContext& c) const {
  double* y = c.out(y_);
  for (size_t i = 0; i < sizes_.size(); ++i) {
    const double* u = c.in(u_[i]);
    y = std::copy(u, u + sizes_[i], y);
  }
}

DemuxBlock::DemuxBlock(std::string name, const std::vector<int>& sizes, const std::string& unit)
    : Block("demux", std::move(name)), sizes_(sizes) {
  PHEAGLE_ASSERT(!sizes.empty());
  u_ = declare_input("u", std::accumulate(sizes.begin(), sizes.end(), 0), unit, true, "vector to split");
  for (size_t i = 0; i < sizes.size(); ++i)
    y_.push_back(declare_output(indexed_name("y", static_cast<int>(i) + 1), sizes[i], unit, true,
                                indexed_name("piece ", static_cast<int>(i) + 1)));
  declare_param("sizes", as_doubles(sizes), "", false, "width of each output");
}

void DemuxBlock::calc_direct_outputs(const BlockContext& c) const {
  const double* u = c.in(u_);
  for (size_t i = 0; i < sizes_.size(); ++i) {
    std::copy(u, u + sizes_[i], c.out(y_[i]));
    u += sizes_[i];
  }
}

BlockType mux_block_type() {
  return BlockType{
      "mux", "control", "concatenate signals into a vector", "y = [u1; u2; ...; uN]",
      "sizes = [1, 1, 2]\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        return std::make_unique<MuxBlock>(name, read_sizes(p), read_unit(p));
      }};
}

BlockType demux_block_type() {
  return BlockType{
      "demux", "control", "split a vector into signals", "[y1; y2; ...; yN] = u",
      "sizes = [2, 1]\n",
      [](const std::string& name, const Config& p, const LoadContext&) -> std::unique_ptr<Block> {
        return std::make_unique<DemuxBlock>(name, read_sizes(p), read_unit(p));
      }};
}

}  // namespace pheagle
