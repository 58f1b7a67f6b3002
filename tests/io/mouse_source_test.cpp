// The mouse yoke from real SDL_Event structs (and once through SDL's own
// queue): centre is zero, an offset gives the dead-zone-and-expo deflection
// worked out here from the formula, the lag's step response is the analytic
// first-order 1 - exp(-t / tau) at any frame rate, the wheel throttle slews
// at its limit, the right button (or Shift) turns horizontal motion into
// pedal, and the yoke only flies while toggled on.
#include "io/mouse_source.h"

#include <SDL.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace pheagle {
namespace {

SDL_Event motion(int x, int y, Uint32 buttons = 0) {
  SDL_Event e{};
  e.type = SDL_MOUSEMOTION;
  e.motion.x = x;
  e.motion.y = y;
  e.motion.state = buttons;
  return e;
}

SDL_Event button(Uint8 which, bool down, int x, int y) {
  SDL_Event e{};
  e.type = down ? SDL_MOUSEBUTTONDOWN : SDL_MOUSEBUTTONUP;
  e.button.button = which;
  e.button.state = down ? SDL_PRESSED : SDL_RELEASED;
  e.button.x = x;
  e.button.y = y;
  return e;
}

SDL_Event wheel(int notches, bool flipped = false) {
  SDL_Event e{};
  e.type = SDL_MOUSEWHEEL;
  e.wheel.y = notches;
  e.wheel.preciseY = static_cast<float>(notches);
  e.wheel.direction = flipped ? SDL_MOUSEWHEEL_FLIPPED : SDL_MOUSEWHEEL_NORMAL;
  return e;
}

SDL_Event key(SDL_Keycode k, bool down, int repeat = 0) {
  SDL_Event e{};
  e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
  e.key.repeat = static_cast<Uint8>(repeat);
  e.key.keysym.sym = k;
  return e;
}

// The shaping written out again here: clamp, dead zone d rescaled to full
// travel, then expo e.
double shaped(double u, double d, double e) {
  u = std::clamp(u, -1.0, 1.0);
  const double m = std::abs(u) <= d ? 0.0 : (std::abs(u) - d) / (1 - d);
  const double s = u < 0 ? -m : m;
  return (1 - e) * s + e * s * s * s;
}

MouseOptions instant() {  // no lag: the output is the mapped target
  MouseOptions o;
  o.smoothing_tau_s = 0;
  return o;
}

constexpr int kW = 800, kH = 600;

// Straight pointer-to-stick (no dead zone, no expo) with a lag of tau_s.
MouseOptions linear_lagged(double tau_s) {
  MouseOptions o;
  o.smoothing_tau_s = tau_s;
  o.dead_zone = 0;
  o.expo = 0;
  return o;
}

TEST(MouseYoke, CentreIsZeroAndOffsetsMapThroughDeadZoneAndExpo) {
  MouseOptions o = instant();
  o.full_deflection_fraction = 0.8;  // full at 320 px right of centre, 240 px above
  o.dead_zone = 0.1;
  o.expo = 0.5;
  MouseSource m(o);
  m.set_window_size(kW, kH);
  m.toggle();
  m.handle_event(motion(400, 300));
  m.advance(0.01);
  EXPECT_EQ(m.sample().elevator, 0.0);
  EXPECT_EQ(m.sample().aileron, 0.0);
  EXPECT_EQ(m.sample().rudder, 0.0);

  m.handle_event(motion(400 + 160, 300 - 60));  // half the way right, a quarter up
  m.advance(0.01);
  EXPECT_NEAR(m.sample().aileron, shaped(160.0 / 320.0, 0.1, 0.5), 1e-15);
  EXPECT_NEAR(m.sample().elevator, shaped(60.0 / 240.0, 0.1, 0.5), 1e-15);  // above = push = +
  // By hand: u = 0.5 -> (0.5 - 0.1) / 0.9 = 4/9 -> 0.5 (4/9) + 0.5 (4/9)^3.
  EXPECT_NEAR(m.sample().aileron, 2.0 / 9.0 + 32.0 / 729.0, 1e-15);

  m.handle_event(motion(400 - 16, 300 + 12));  // 0.05 of the travel: inside the dead zone
  m.advance(0.01);
  EXPECT_EQ(m.sample().aileron, 0.0);
  EXPECT_EQ(m.sample().elevator, 0.0);

  m.handle_event(motion(0, kH - 1));  // beyond full deflection: clamped at the stops
  m.advance(0.01);
  EXPECT_DOUBLE_EQ(m.sample().aileron, -1.0);
  EXPECT_DOUBLE_EQ(m.sample().elevator, -1.0);  // below = pull = nose up
  m.handle_event(motion(400 + 320, 300));
  m.advance(0.01);
  EXPECT_DOUBLE_EQ(m.sample().aileron, 1.0);  // exactly at f of the half-width
  EXPECT_DOUBLE_EQ(m.channel().read().aileron, 1.0);  // published
}

TEST(MouseYoke, ResizedWindowMovesTheCentre) {
  MouseOptions o = instant();
  o.dead_zone = 0;
  o.expo = 0;
  MouseSource m(o);
  m.set_window_size(kW, kH);
  m.toggle();
  SDL_Event r{};
  r.type = SDL_WINDOWEVENT;
  r.window.event = SDL_WINDOWEVENT_SIZE_CHANGED;
  r.window.data1 = 1000;
  r.window.data2 = 400;
  m.handle_event(r);
  m.handle_event(motion(500 + 200, 200));
  m.advance(0.01);
  EXPECT_NEAR(m.sample().aileron, 200.0 / (0.8 * 500.0), 1e-15);
  EXPECT_EQ(m.sample().elevator, 0.0);
}

TEST(MouseYoke, LagStepResponseIsFirstOrderAtAnyFrameRate) {
  MouseSource m(linear_lagged(0.1));
  m.set_window_size(kW, kH);
  m.toggle();
  m.advance(0.01);
  m.handle_event(motion(400 + 160, 300));  // a step to 0.5
  double t = 0;
  for (int i = 0; i < 10; ++i) {
    m.advance(0.01);
    t += 0.01;
  }
  EXPECT_NEAR(m.sample().aileron, 0.5 * (1 - std::exp(-t / 0.1)), 1e-12);
  EXPECT_NEAR(m.sample().aileron, 0.5 * 0.632120558828558, 1e-9);  // 63 % at t = tau
  // Uneven frames (7, 23, 16, 4, 31 ms ...) land on the same curve.
  const double frames[] = {0.007, 0.023, 0.016, 0.004, 0.031, 0.012, 0.05, 0.009};
  for (double dt : frames) {
    m.advance(dt);
    t += dt;
    EXPECT_NEAR(m.sample().aileron, 0.5 * (1 - std::exp(-t / 0.1)), 1e-12) << "t = " << t;
  }
  // Never past the target, and there in the end.
  for (int i = 0; i < 300; ++i) m.advance(0.01);
  EXPECT_LE(m.sample().aileron, 0.5 + 1e-15);
  EXPECT_NEAR(m.sample().aileron, 0.5, 1e-12);
}

TEST(MouseYoke, WheelStepsTheThrottleAndTheLeverSlewsAtItsLimit) {
  MouseOptions o;
  o.throttle_step = 0.05;
  o.throttle_rate_per_s = 0.5;
  MouseSource m(o);
  m.set_throttle_origin(0.6);
  m.set_window_size(kW, kH);
  EXPECT_FALSE(m.handle_event(wheel(1)));  // off: the wheel is not the throttle
  m.toggle();
  m.advance(0.01);
  EXPECT_FALSE(m.sample().throttle_valid);  // the block flies trim until the wheel turns
  EXPECT_TRUE(m.handle_event(wheel(4)));   // 4 notches: target 0.6 + 0.2
  EXPECT_NEAR(m.throttle_target(), 0.8, 1e-15);
  double prev = 0.6;
  for (int i = 1; i <= 20; ++i) {
    m.advance(0.01);
    EXPECT_TRUE(m.sample().throttle_valid);
    EXPECT_NEAR(m.sample().throttle - prev, 0.5 * 0.01, 1e-12) << i;  // at the limit, no faster
    prev = m.sample().throttle;
  }
  EXPECT_NEAR(m.sample().throttle, 0.6 + 0.5 * 0.2, 1e-12);
  EXPECT_TRUE(m.throttle_slewing());
  for (int i = 0; i < 30; ++i) m.advance(0.01);
  EXPECT_EQ(m.sample().throttle, m.throttle_target());  // arrives exactly, and stays
  EXPECT_FALSE(m.throttle_slewing());
  m.handle_event(wheel(3, true));  // "natural" scrolling: flipped, so down
  EXPECT_NEAR(m.throttle_target(), 0.65, 1e-12);
  m.handle_event(wheel(-100));
  EXPECT_EQ(m.throttle_target(), 0.0);  // clamped at idle
  for (int i = 0; i < 10; ++i) m.advance(0.02);
  EXPECT_NEAR(m.sample().throttle, 0.8 - 0.5 * 0.2, 1e-12);  // same rate with 20 ms frames
}

TEST(MouseYoke, RightDragIsPedalAndTheAileronHoldsWhereTheDragBegan) {
  MouseOptions o = instant();
  o.dead_zone = 0;
  o.expo = 0;
  o.rudder_full_fraction = 0.5;  // full pedal at 200 px of drag
  MouseSource m(o);
  m.set_window_size(kW, kH);
  m.toggle();
  m.handle_event(motion(480, 300));
  m.advance(0.01);
  EXPECT_NEAR(m.sample().aileron, 80.0 / 320.0, 1e-15);
  EXPECT_TRUE(m.handle_event(button(SDL_BUTTON_RIGHT, true, 480, 300)));
  EXPECT_TRUE(m.rudder_mode());
  m.handle_event(motion(580, 360, SDL_BUTTON_RMASK));
  m.advance(0.01);
  EXPECT_NEAR(m.sample().rudder, 100.0 / 200.0, 1e-15);
  EXPECT_NEAR(m.sample().aileron, 80.0 / 320.0, 1e-15);  // held
  EXPECT_NEAR(m.sample().elevator, -60.0 / 240.0, 1e-15);  // pitch still follows
  m.handle_event(motion(180, 300, SDL_BUTTON_RMASK));  // 300 px left: full left pedal
  m.advance(0.01);
  EXPECT_DOUBLE_EQ(m.sample().rudder, -1.0);
  m.handle_event(button(SDL_BUTTON_RIGHT, false, 180, 300));
  m.advance(0.01);
  EXPECT_EQ(m.sample().rudder, 0.0);                      // pedals centre
  EXPECT_NEAR(m.sample().aileron, 80.0 / 320.0, 1e-15);  // pointer put back where the drag began

  // Shift does the same; a release lost to another window ends the hold.
  m.handle_event(key(SDLK_LSHIFT, true));
  m.handle_event(motion(530, 300));
  m.advance(0.01);
  EXPECT_NEAR(m.sample().rudder, 50.0 / 200.0, 1e-15);
  SDL_Event lost{};
  lost.type = SDL_WINDOWEVENT;
  lost.window.event = SDL_WINDOWEVENT_FOCUS_LOST;
  m.handle_event(lost);
  EXPECT_FALSE(m.rudder_mode());
  m.handle_event(button(SDL_BUTTON_RIGHT, true, 480, 300));
  m.handle_event(motion(500, 300, 0));  // moved with no button down: the release went elsewhere
  EXPECT_FALSE(m.rudder_mode());
}

TEST(MouseYoke, TogglesOnMiddleButtonAndKeyEngagesAtCentreAndReturnsWhenOff) {
  MouseSource m(linear_lagged(0.05));
  m.set_window_size(kW, kH);
  m.handle_event(motion(720, 60));  // far up and right, yoke off
  m.advance(0.01);
  EXPECT_FALSE(m.on());
  EXPECT_EQ(m.sample().aileron, 0.0);
  EXPECT_FALSE(m.handle_event(button(SDL_BUTTON_RIGHT, true, 720, 60)));  // off: no pedal
  EXPECT_FALSE(m.rudder_mode());

  EXPECT_TRUE(m.handle_event(button(SDL_BUTTON_MIDDLE, true, 720, 60)));
  EXPECT_TRUE(m.on());
  m.advance(0.01);
  EXPECT_EQ(m.sample().aileron, 0.0);  // engaging puts the pointer at the centre: no kick
  m.handle_event(button(SDL_BUTTON_MIDDLE, false, 400, 300));
  EXPECT_TRUE(m.on());  // the release does not toggle back
  m.handle_event(motion(400 + 256, 300));  // 0.8 of the travel
  for (int i = 0; i < 200; ++i) m.advance(0.01);
  EXPECT_NEAR(m.sample().aileron, 0.8, 1e-9);

  EXPECT_TRUE(m.handle_event(key(SDLK_m, true)));
  EXPECT_FALSE(m.on());
  m.handle_event(key(SDLK_m, true, 1));  // key repeat: still one toggle
  EXPECT_FALSE(m.on());
  m.handle_event(key(SDLK_m, false));
  // Off: the controls go back to centre through the lag, active() until they are there.
  m.advance(0.05);
  EXPECT_NEAR(m.sample().aileron, 0.8 * std::exp(-1.0), 1e-9);
  EXPECT_TRUE(m.active());
  for (int i = 0; i < 100; ++i) m.advance(0.01);
  EXPECT_FALSE(m.active());
  EXPECT_LT(std::abs(m.sample().aileron), 1e-6);

  MouseOptions no_key;
  no_key.toggle_key = 0;
  MouseSource n(no_key);
  EXPECT_FALSE(n.handle_event(key(SDLK_m, true)));
  n.toggle();
  EXPECT_TRUE(n.on());
}

TEST(MouseYoke, EventsThroughSdlsOwnQueue) {
  ASSERT_EQ(SDL_InitSubSystem(SDL_INIT_EVENTS), 0) << SDL_GetError();
  MouseOptions o = instant();
  o.dead_zone = 0;
  o.expo = 0;
  MouseSource m(o);
  m.set_window_size(kW, kH);
  SDL_Event toggle = button(SDL_BUTTON_MIDDLE, true, 400, 300), move = motion(400, 300 - 120);
  ASSERT_EQ(SDL_PushEvent(&toggle), 1) << SDL_GetError();
  ASSERT_EQ(SDL_PushEvent(&move), 1) << SDL_GetError();
  SDL_Event e;
  int used = 0;
  while (SDL_PollEvent(&e)) used += m.handle_event(e) ? 1 : 0;
  m.advance(0.01);
  EXPECT_EQ(used, 2);
  EXPECT_NEAR(m.sample().elevator, 0.5, 1e-15);  // 120 px of 240
  SDL_QuitSubSystem(SDL_INIT_EVENTS);
}

TEST(MouseYoke, RejectsOptionsOutsideTheirRanges) {
  auto bad = [](auto set, const char* name) {
    MouseOptions o;
    set(o);
    try {
      MouseSource m(o);
      ADD_FAILURE() << name << " accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("found"), std::string::npos) << e.what();
    }
  };
  bad([](MouseOptions& o) { o.full_deflection_fraction = 0.05; }, "full_deflection_fraction");
  bad([](MouseOptions& o) { o.full_deflection_fraction = 1.5; }, "full_deflection_fraction");
  bad([](MouseOptions& o) { o.dead_zone = 0.6; }, "dead_zone");
  bad([](MouseOptions& o) { o.dead_zone = -0.1; }, "dead_zone");
  bad([](MouseOptions& o) { o.expo = 1.2; }, "expo");
  bad([](MouseOptions& o) { o.smoothing_tau_s = -0.01; }, "smoothing_tau_s");
  bad([](MouseOptions& o) { o.smoothing_tau_s = 2; }, "smoothing_tau_s");
  bad([](MouseOptions& o) { o.rudder_full_fraction = 0; }, "rudder_full_fraction");
  bad([](MouseOptions& o) { o.throttle_step = 0; }, "throttle_step");
  bad([](MouseOptions& o) { o.throttle_rate_per_s = 0; }, "throttle_rate_per_s");
  bad([](MouseOptions& o) { o.throttle_rate_per_s = INFINITY; }, "throttle_rate_per_s");
  EXPECT_NO_THROW(MouseSource{});
}

}  // namespace
}  // namespace pheagle
