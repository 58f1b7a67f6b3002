#pragma once
// The process's force safety for a flight (issue 14 item 4): made from the
// scenario's one force_safety block (safety/force_safety_block.h) and bound
// to it, and the wind-down that ramps the forces to zero at the end of a
// run while it goes on recording.
//
//   auto forces = make_force_safety(sim, realtime);   // null: no force_safety block
//   forces->add_sink(&haptic);                         // outputs, before the run
//   ForceWindDown wd(*forces);  options.wind_down = &wd;
#include <memory>

#include "safety/force_safety.h"
#include "sim/simulation.h"
#include "sim/wind_down.h"

namespace pheagle {

// Null when the diagram has no force_safety block; InputError when it has
// more than one (there is one stage per process). `wall_clock`: the stage's
// dt is wall-clock time (real-time flights), else the sim step.
std::unique_ptr<safety::ForceSafety> make_force_safety(Simulation& sim, bool wall_clock);

// Holds the cause that ended the run (a signal, a freeze, else stop) and
// asks for steps until every force is zero: ramp_out_s, plus a step.
class ForceWindDown final : public WindDown {
 public:
  explicit ForceWindDown(safety::ForceSafety& forces) : forces_(forces) {}
  void begin(int stop_signal, bool frozen) override;
  bool more() override;
  void idle() override { forces_.tick_idle(); }

 private:
  safety::ForceSafety& forces_;
  int left_ = 0;
};

}  // namespace pheagle
