#pragma once
// Something that puts stick forces into the world: the cab station's force
// D/A channels (local cards or the I/O node), an SDL haptic device, a test's
// recorder of what reached the output. It accepts only SafeForces, which
// only the safety stage can make (safety/safe_forces.h), and it is called
// only by ForceOutputs (safety/force_outputs.h), under its lock: from the
// sim thread with each fresh command, from the watchdog thread with zero.
// tests/safety/single_writer_test.cpp checks that no other source calls it.
#include "safety/safe_forces.h"

namespace pheagle::safety {

class ForceSink {
 public:
  virtual ~ForceSink() = default;
  // Must not allocate, block for long or throw: it runs in the sim step.
  virtual void write_forces(const SafeForces& forces) = 0;
};

}  // namespace pheagle::safety
