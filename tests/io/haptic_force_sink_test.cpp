// The desktop force feedback (io/haptic_force_sink.h) with SDL's virtual
// joysticks. SDL 2.26's virtual joysticks have rumble callbacks but no
// SDL_Haptic device (SDL_JoystickIsHaptic is 0 for them, and the Linux
// haptic driver lists only evdev devices with FF bits), so the test asserts
// what issue 14 allows there: the clear refusal, no sink, and a flight that
// goes on (its stage keeps running without the device).
#include <gtest/gtest.h>

#include "io/haptic_force_sink.h"
#include "safety/force_safety.h"
#include "support/virtual_stick.h"

namespace pheagle {
namespace {

class HapticForceSinkTest : public testing::VirtualJoystickTest {};

TEST_F(HapticForceSinkTest, AVirtualStickWithoutForceFeedbackIsRefusedClearly) {
  testing::VirtualStick stick("PhEagle virtual stick");
  ASSERT_EQ(SDL_JoystickIsHaptic(stick.joystick()), 0) << "SDL's virtual joysticks grew haptics: test the effect now";
  const HapticOpenResult r = open_haptic_for_joystick(stick.joystick());
  EXPECT_EQ(r.sink, nullptr);
  EXPECT_EQ(r.message,
            "joystick 'PhEagle virtual stick' has no force feedback (SDL_JoystickIsHaptic): flying without stick forces");
}

TEST_F(HapticForceSinkTest, NoForceFeedbackDeviceIsRefusedClearly) {
  const HapticOpenResult r = open_first_haptic();
  if (r.sink) GTEST_SKIP() << "this machine has a force-feedback device: " << r.message;
  EXPECT_TRUE(r.message == "no force-feedback device (SDL_NumHaptics = 0): flying without stick forces" ||
              r.message.find("SDL's haptic subsystem did not start") == 0)
      << r.message;
  EXPECT_NE(r.message.find("flying without stick forces"), std::string::npos);
}

TEST_F(HapticForceSinkTest, TheFlightGoesOnWithoutTheDevice) {
  testing::VirtualStick stick("PhEagle virtual stick");
  const HapticOpenResult r = open_haptic_for_joystick(stick.joystick());
  ASSERT_EQ(r.sink, nullptr);
  safety::ForceSafety forces(safety::ForceLimits{}, 0.01, false);
  for (int k = 0; k < 150; ++k) forces.step({30, 0, 0});  // no sink: the stage runs all the same
  EXPECT_DOUBLE_EQ(forces.output().force_lbf(safety::ForceAxis::pitch), 30.0);
}

}  // namespace
}  // namespace pheagle
