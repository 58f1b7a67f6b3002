// The fly window's desktop inceptors under Xvfb, through real SDL events
// pushed into the window's own queue: M turns the mouse yoke on, the
// pointer above the centre pushes the stick by the mapped amount (worked
// out here from the documented formula), M again hands back to the keys;
// and with SDL's joystick subsystem made to fail (tests/support/
// sdl_joystick_fault.h) the window still starts and the keys fly.
#include <SDL.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "support/sdl_joystick_fault.h"  // the one include in render_tests
#include "io/mouse_source.h"
#include "ui/fly_window.h"
#include "support/sdl_key_events.h"

namespace pheagle {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using testing::push_key;

void push_motion(int x, int y) {
  SDL_Event e{};
  e.type = SDL_MOUSEMOTION;
  e.motion.x = x;
  e.motion.y = y;
  SDL_PushEvent(&e);
}

struct Window {
  Window() {
    dir = fs::temp_directory_path() / ("pheagle_fly_inceptors_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    FlyWindowOptions o;
    o.width_px = 480;
    o.height_px = 360;
    o.vsync = false;
    o.screenshot_dir = dir.string();
    o.joystick.calibration_file = dir / "joysticks.toml";
    o.joystick.name_filter = "no such stick";  // a stick on the CI machine must not fly this test
    win = std::make_unique<FlyWindow>(o, commands);
    win->start();
    frames(5);
  }
  ~Window() {
    win->stop();
    fs::remove_all(dir);
  }
  void frames(std::uint64_t n) {
    const std::uint64_t until_n = win->frames_drawn() + n;
    const auto until = std::chrono::steady_clock::now() + 20s;
    while (win->frames_drawn() < until_n && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(2ms);
  }
  // The pilot's sample after `s` seconds and at least 3 more frames.
  InceptorSample pilot_after(std::chrono::milliseconds s) {
    std::this_thread::sleep_for(s);
    frames(3);
    return win->pilot().read();
  }
  fs::path dir;
  CommandQueue commands;
  std::unique_ptr<FlyWindow> win;
};

double shaped(double u, double dead, double expo) {
  const double m = (u - dead) / (1 - dead);
  return (1 - expo) * m + expo * m * m * m;
}

TEST(FlyWindowInceptors, MouseYokeFliesWhenOnAndHandsBackToTheKeys) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "needs a display (xvfb-run -a)";
  Window w;
  push_motion(240, 100);  // yoke off: the pointer does not fly
  EXPECT_EQ(w.pilot_after(200ms).elevator, 0.0);

  push_key(SDLK_m, true);
  push_key(SDLK_m, false);
  w.frames(10);  // the engage warps the pointer to the centre; let that motion come through
  push_motion(240, 180 - 72);  // 72 of the 0.8 x 180 = 144 points to full push
  const MouseOptions d;        // the window's options: the defaults
  const double want = shaped(72.0 / 144.0, d.dead_zone, d.expo);
  const InceptorSample on = w.pilot_after(800ms);  // > 10 lag time constants
  EXPECT_TRUE(on.connected);
  EXPECT_NEAR(on.elevator, want, 1e-3);
  EXPECT_NEAR(on.aileron, 0.0, 1e-3);

  push_key(SDLK_m, true);  // off: back to centre, then the keys
  push_key(SDLK_m, false);
  EXPECT_LT(std::abs(w.pilot_after(800ms).elevator), 0.005);
  push_key(SDLK_DOWN, true);
  const InceptorSample keys = w.pilot_after(150ms);
  push_key(SDLK_DOWN, false);
  EXPECT_LT(keys.elevator, -0.1);  // the keys fly again (a pull)
}

TEST(FlyWindowInceptors, WithoutAJoystickSubsystemTheWindowStartsAndTheKeysFly) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "needs a display (xvfb-run -a)";
  testing::fail_sdl_joystick_init = true;
  const int failures = testing::sdl_joystick_init_failures.load();
  {
    Window w;  // starting throws if the window does not fall back
    EXPECT_TRUE(w.win->running());
    EXPECT_EQ(testing::sdl_joystick_init_failures.load(), failures + 1);
    push_key(SDLK_UP, true);
    const InceptorSample p = w.pilot_after(150ms);
    push_key(SDLK_UP, false);
    EXPECT_TRUE(p.connected);
    EXPECT_GT(p.elevator, 0.1);  // a push, from the keyboard
  }
  testing::fail_sdl_joystick_init = false;
}

}  // namespace
}  // namespace pheagle
