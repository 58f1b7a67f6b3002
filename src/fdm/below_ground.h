#pragma once
// below_ground: watches a vehicle with no ground contact and says when its
// c.g. goes below the ground, so a run stops (or, for a validation run that
// asks for it, flies on with a warning) instead of flying silently through
// the earth. The scenario loader adds one, "ground_watch", beside every
// [aircraft] 6-DOF; the flight ends through the same path as a gear crash
// (OutputMeaning::crashed_flag, sim/crash_watch.h).
//
// @system below_ground
//   Input:   alt_ft (1, ft, feedthrough)   the vehicle's c.g. altitude
//   Outputs: below_ground_flag (1, "1", direct)  1 from the first step
//              alt_ft < ground_alt_ft (latched until reset); declared
//              OutputMeaning::crashed_flag
//            alt_ft (1, ft, direct)        the altitude watched (for the message)
//            ground_alt_ft (1, ft, direct) the ground it is watched against
//   Discrete state: below_ground (the latch; reset and snapshots restore it)
//   Param:   ground_alt_ft (0 ft, tunable): the height of the ground, the
//            scenery's flat ground plane (the NED origin, 0 ft; a scenery's
//            hills are drawn, not flown against)
#include <string>

#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class BelowGroundBlock final : public Block {
 public:
  BelowGroundBlock(std::string name, double ground_alt_ft);

  void calc_direct_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;

 private:
  InputPort alt_;
  OutputPort flag_, alt_out_, ground_out_;
  Param ground_;
};

BlockType below_ground_block_type();

}  // namespace pheagle
