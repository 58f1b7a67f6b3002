#pragma once
// The one watch over a flight's crash flags: every output a block declares
// OutputMeaning::crashed_flag (a gear point driven through the ground, a
// vehicle with no gear gone below the ground). The executive (`run`, batch)
// stops on it and the flight session (`fly`) pauses on it, both through
// this class, so a crash is told the same way everywhere:
//   "below ground at t = 12.340 s (alt_ft = -0.52, ground_alt_ft = 0) [ground_watch]"
// The words come from the flag's port name ("below_ground_flag" -> "below
// ground", "crashed_flag" -> "crashed"), the numbers from the detecting
// block's other one-number outputs.
//
// Usage (after sim.initialize()):
//   CrashWatch watch(sim);
//   ... sim.step(); if (watch.rose()) log(watch.describe(sim));
#include <string>
#include <vector>

#include "sim/simulation.h"

namespace pheagle {

class CrashWatch {
 public:
  explicit CrashWatch(const Simulation& sim);

  // True once at the step a flag first rises; after all flags fall again
  // (reset, restore) the watch re-arms. Allocates nothing.
  bool rose();
  bool crashed() const { return crashed_; }
  bool watching() const { return !flags_.empty(); }
  // What crashed, when and where (the first raised flag); "" when none is up.
  std::string describe(const Simulation& sim) const;

 private:
  struct Flag {
    const double* value;
    std::string block, port;
  };
  std::vector<Flag> flags_;
  bool crashed_ = false;
};

}  // namespace pheagle
