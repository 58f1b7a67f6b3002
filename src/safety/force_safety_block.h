#pragma once
// force_safety: where a scenario's force commands (the feel's force_lbf per
// axis) enter the one force safety stage, and where the forces that reached
// the outputs come back as signals to record.
//
// @system force_safety
//   Input (feedthrough none; optional: unconnected = no force):
//     command_lbf (3, lbf)   pitch, roll, yaw force commands
//   State outputs (discrete, so a row shows what was written during the
//   step before it):
//     force_lbf (3, lbf)     the forces written to every output
//     force_norm (3, "1")    the same / max_force_lbf (the D/A command)
//     ramp_in_gain ("1")     the ramp-in envelope, 0 .. 1
//     stop_causes ("1")      bit mask of the causes holding the forces at 0
//                            (safety/stop_cause.h; 0 = none)
//   Parameters (not tunable: limits are set before a flight, never in it):
//     max_force_lbf (3, lbf) 50, 25, 100     rate_limit_lbf_per_s (3) 1000, 500, 2000
//     ramp_out_s 0.06 (<= 0.1)               ramp_in_s 1.0
//   Host binding "force_safety": the process's safety::ForceSafety, bound by
//   the flight (app/force_safety_binding.h); its step() runs in this block's
//   update, once a sim step. Unbound (trim, linearization, a scratch
//   context), the block writes nothing and reports zero force.
#include "safety/force_limits.h"
#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle::safety {

class ForceSafetyBlock final : public Block {
 public:
  ForceSafetyBlock(std::string name, const ForceLimits& limits);

  void calc_state_outputs(const BlockContext& c) const override;
  void calc_update(const BlockContext& c, double* xd_next) const override;

  enum State { kForce0 = 0, kNorm0 = 3, kGain = 6, kCauses = 7, kNumStates = 8 };

 private:
  InputPort command_;
  OutputPort force_, norm_, gain_, causes_;
  HostBinding safety_;
};

// The limits a force_safety block was built with, read back from its
// parameters by name (how the flight makes the host that matches it).
ForceLimits force_limits_of(std::span<const double> max_force_lbf, std::span<const double> rate_limit_lbf_per_s,
                            double ramp_out_s, double ramp_in_s);

BlockType force_safety_block_type();

}  // namespace pheagle::safety
