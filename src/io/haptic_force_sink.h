#pragma once
// The desktop stand-in for the cab's torque motors (issue 14 item 5): an
// SDL force-feedback joystick playing the safety stage's forces.
//
// One SDL constant effect, updated with each fresh command: its direction
// (cartesian, x = roll, y = pitch) and level are the stage's normalized
// pitch and roll forces, |level| = 32767 sqrt(roll^2 + pitch^2) clamped to
// full. Yaw has no axis on a stick and is not played. The device's own
// spring and damper effects are NOT used: they would push on the pilot's
// hand without passing through the safety stage; the feel blocks compute
// spring and damping and the stage limits them, so the device plays only
// what the stage let through. A zero command stops the effect; the
// destructor stops every effect and closes the device, so every exit path
// (the stage writes zero first, ForceOutputs at its end) leaves it still.
//
// open_*() never throws: with no haptic subsystem, no force-feedback
// device, or a device without constant effects, the result carries no sink
// and a message saying so, and the flight goes on without forces.
#include <SDL.h>

#include <memory>
#include <string>

#include "safety/force_sink.h"

namespace pheagle {

class HapticForceSink;

struct HapticOpenResult {
  std::unique_ptr<HapticForceSink> sink;  // null: no forces on this desktop
  std::string message;                    // what was opened, or why not
};

// The haptic device of this joystick.
HapticOpenResult open_haptic_for_joystick(SDL_Joystick* joystick);
// The first force-feedback device SDL sees (a wheel, a stick).
HapticOpenResult open_first_haptic();

class HapticForceSink final : public safety::ForceSink {
 public:
  HapticForceSink(SDL_Haptic* haptic, std::string name);
  ~HapticForceSink() override;
  HapticForceSink(const HapticForceSink&) = delete;
  HapticForceSink& operator=(const HapticForceSink&) = delete;

  void write_forces(const safety::SafeForces& forces) override;
  const std::string& name() const { return name_; }

 private:
  void stop();

  SDL_Haptic* haptic_;
  std::string name_;
  SDL_HapticEffect effect_{};
  int effect_id_ = -1;
  bool playing_ = false;
  Sint16 level_ = 0;
  Sint32 dir_x_ = 0, dir_y_ = 0;
};

}  // namespace pheagle
