// The keyboard inceptor: SDL key events (pushed through SDL's own queue)
// move rate-limited followers, which return to centre; the throttle lever
// holds; actions latch once per press.
#include "io/keyboard_source.h"

#include <SDL.h>
#include <gtest/gtest.h>

#include "io/joystick_source.h"
#include "support/sdl_key_events.h"

namespace pheagle {
namespace {

class SdlEvents : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_EQ(SDL_InitSubSystem(SDL_INIT_EVENTS), 0) << SDL_GetError(); }
  void TearDown() override { SDL_QuitSubSystem(SDL_INIT_EVENTS); }
  static void push_key(SDL_Keycode k, bool down) { ASSERT_TRUE(testing::push_key(k, down)) << SDL_GetError(); }
  // What the window thread does every frame.
  static int pump(KeyboardSource& kb) {
    int n = 0;
    SDL_Event e;
    while (SDL_PollEvent(&e)) n += kb.handle_event(e) ? 1 : 0;
    return n;
  }
};

TEST_F(SdlEvents, ArrowKeyMovesTheStickAtTheRateAndReturnsToCentre) {
  KeyboardSource kb;  // 2 per second
  push_key(SDLK_UP, true);
  EXPECT_EQ(pump(kb), 1);
  for (int i = 0; i < 10; ++i) kb.advance(0.01);
  EXPECT_NEAR(kb.sample().elevator, 0.2, 1e-12);  // 10 x 0.01 s x 2 /s
  for (int i = 0; i < 60; ++i) kb.advance(0.01);
  EXPECT_DOUBLE_EQ(kb.sample().elevator, 1.0);    // limited at full stick
  push_key(SDLK_UP, false);
  pump(kb);
  for (int i = 0; i < 25; ++i) kb.advance(0.01);
  EXPECT_NEAR(kb.sample().elevator, 0.5, 1e-12);  // back toward centre at the same rate
  for (int i = 0; i < 30; ++i) kb.advance(0.01);
  EXPECT_DOUBLE_EQ(kb.sample().elevator, 0.0);
  // Published: the sim thread's view is the same.
  EXPECT_DOUBLE_EQ(kb.channel().read().elevator, 0.0);
}

TEST_F(SdlEvents, BrakeKeyAppliesTheBrakesAtTheStickRateAndReleasesThem) {
  KeyboardSource kb;  // 2 per second
  push_key(SDLK_b, true);
  EXPECT_EQ(pump(kb), 1);
  for (int i = 0; i < 25; ++i) kb.advance(0.01);
  EXPECT_NEAR(kb.sample().brake, 0.5, 1e-12);  // 0.25 s x 2 /s
  for (int i = 0; i < 50; ++i) kb.advance(0.01);
  EXPECT_DOUBLE_EQ(kb.sample().brake, 1.0);    // full, held
  push_key(SDLK_b, false);
  pump(kb);
  for (int i = 0; i < 60; ++i) kb.advance(0.01);
  EXPECT_DOUBLE_EQ(kb.sample().brake, 0.0);
  EXPECT_DOUBLE_EQ(kb.sample().elevator, 0.0);  // the brake key moves nothing else
}

TEST_F(SdlEvents, WasdRollAndPedalsFollowTheirKeysAndOpposingKeysCancel) {
  KeyboardSource kb;
  push_key(SDLK_a, true);
  push_key(SDLK_e, true);
  pump(kb);
  for (int i = 0; i < 5; ++i) kb.advance(0.02);
  EXPECT_NEAR(kb.sample().aileron, -0.2, 1e-12);
  EXPECT_NEAR(kb.sample().rudder, 0.2, 1e-12);
  push_key(SDLK_d, true);  // both roll keys: target 0
  pump(kb);
  for (int i = 0; i < 5; ++i) kb.advance(0.02);
  EXPECT_NEAR(kb.sample().aileron, 0.0, 1e-12);
}

TEST_F(SdlEvents, ThrottleStartsAtTrimAndStaysWhereLeft) {
  KeyboardSource kb;
  kb.set_throttle_origin(0.6);
  kb.advance(0.01);
  EXPECT_FALSE(kb.sample().throttle_valid);  // the block flies trim until a throttle key
  push_key(SDLK_PAGEUP, true);
  pump(kb);
  for (int i = 0; i < 100; ++i) kb.advance(0.01);
  EXPECT_TRUE(kb.sample().throttle_valid);
  EXPECT_NEAR(kb.sample().throttle, 0.6 + 0.25, 1e-9);
  push_key(SDLK_PAGEUP, false);
  pump(kb);
  for (int i = 0; i < 100; ++i) kb.advance(0.01);
  EXPECT_NEAR(kb.sample().throttle, 0.85, 1e-9);  // a lever, not a spring
  push_key(SDLK_MINUS, true);
  pump(kb);
  for (int i = 0; i < 1000; ++i) kb.advance(0.01);
  EXPECT_DOUBLE_EQ(kb.sample().throttle, 0.0);  // clamped at idle
}

TEST_F(SdlEvents, ActionKeysLatchOncePerPressAndOtherKeysAreIgnored) {
  KeyboardSource kb;
  push_key(SDLK_p, true);
  push_key(SDLK_p, true);  // key repeat: still one press
  push_key(SDLK_F5, true);
  EXPECT_EQ(pump(kb), 2);
  EXPECT_EQ(kb.take_actions(), std::uint32_t{kActionPause});
  EXPECT_EQ(kb.take_actions(), 0u);
  push_key(SDLK_p, false);
  push_key(SDLK_r, true);
  pump(kb);
  EXPECT_EQ(kb.take_actions(), std::uint32_t{kActionReset});
}

}  // namespace
}  // namespace pheagle
