#include "fdm/below_ground.h"

#include <cmath>

namespace pheagle {

BelowGroundBlock::BelowGroundBlock(std::string name, double ground_alt_ft) : Block("below_ground", std::move(name)) {
  alt_ = declare_input("alt_ft", 1, "ft", true, "the vehicle's c.g. altitude");
  flag_ = declare_output("below_ground_flag", 1, "1", true,
                         "1 once alt_ft went below ground_alt_ft (latched until reset)");
  alt_out_ = declare_output("alt_ft", 1, "ft", true, "the altitude watched");
  ground_out_ = declare_output("ground_alt_ft", 1, "ft", true, "the ground it is watched against");
  declare_discrete_state("below_ground", "1");
  set_meaning(flag_, OutputMeaning::crashed_flag);
  ground_ = declare_param("ground_alt_ft", ground_alt_ft, "ft", true,
                          "height of the ground (the scenery's flat ground plane is 0 ft)");
}

void BelowGroundBlock::calc_direct_outputs(const BlockContext& c) const {
  const double alt = c.in(alt_)[0], ground = c.param(ground_);
  c.out(alt_out_)[0] = alt;
  c.out(ground_out_)[0] = ground;
  c.out(flag_)[0] = (alt < ground || c.xd()[0] != 0) ? 1.0 : 0.0;
}

void BelowGroundBlock::calc_update(const BlockContext& c, double* xd_next) const {
  xd_next[0] = c.out(flag_)[0];  // the major evaluation at t_n already holds max(latch, below now)
}

namespace {

std::unique_ptr<Block> make_below_ground(const std::string& name, const Config& p, const LoadContext&) {
  const double ground = p.number("ground_alt_ft", 0.0, "ft");
  if (!std::isfinite(ground)) p.fail("ground_alt_ft", "a finite height in ft", p.describe("ground_alt_ft"));
  return std::make_unique<BelowGroundBlock>(name, ground);
}

}  // namespace

BlockType below_ground_block_type() {
  return BlockType{
      "below_ground", "flight model",
      "says when a vehicle with no ground contact goes below the ground: the run stops there "
      "([sim] stop_below_ground = false flies on, with a warning)",
      "below_ground_flag = 1 when alt_ft < ground_alt_ft, latched until reset\n"
      "declared OutputMeaning::crashed_flag: `run` and batch stop with exit 5, `fly` pauses as after a crash\n"
      "added as \"ground_watch\" beside every [aircraft] 6-DOF (alt_ft = aircraft.alt_ft)",
      "ground_alt_ft = 0\n",
      make_below_ground};
}

}  // namespace pheagle
