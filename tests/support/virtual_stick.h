#pragma once
// A virtual flight stick through SDL's virtual-joystick API, attached on
// construction and detached by unplug() or the destructor: the joystick
// path tested without hardware. The SDL joystick subsystem must be up.
#include <SDL.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "io/joystick_source.h"
#include "sim/input_error.h"

namespace pheagle::testing {

class VirtualStick {
 public:
  explicit VirtualStick(const char* name = "PhEagle virtual stick", int axes = 4, int buttons = 8) {
    SDL_VirtualJoystickDesc d{};
    d.version = SDL_VIRTUAL_JOYSTICK_DESC_VERSION;
    d.type = SDL_JOYSTICK_TYPE_FLIGHT_STICK;
    d.naxes = static_cast<Uint16>(axes);
    d.nbuttons = static_cast<Uint16>(buttons);
    d.name = name;
    const int index = SDL_JoystickAttachVirtualEx(&d);
    PHEAGLE_ASSERT(index >= 0);
    js_ = SDL_JoystickOpen(index);
    PHEAGLE_ASSERT(js_ != nullptr);
    id_ = SDL_JoystickInstanceID(js_);
  }
  ~VirtualStick() { unplug(); }
  VirtualStick(const VirtualStick&) = delete;
  VirtualStick& operator=(const VirtualStick&) = delete;

  SDL_Joystick* joystick() const { return js_; }
  void axis(int a, Sint16 v) { SDL_JoystickSetVirtualAxis(js_, a, v); }
  void button(int b, bool down) { SDL_JoystickSetVirtualButton(js_, b, down ? 1 : 0); }
  std::string guid() const {
    char g[64] = {};
    SDL_JoystickGetGUIDString(SDL_JoystickGetGUID(js_), g, sizeof g);
    return g;
  }
  void unplug() {
    if (js_ == nullptr) return;
    for (int i = 0; i < SDL_NumJoysticks(); ++i)
      if (SDL_JoystickGetDeviceInstanceID(i) == id_) SDL_JoystickDetachVirtual(i);
    SDL_JoystickClose(js_);
    js_ = nullptr;
  }

 private:
  SDL_Joystick* js_ = nullptr;
  SDL_JoystickID id_ = -1;
};

// A test with SDL's joystick subsystem up and a JoystickSource's options
// that see only PhEagle's virtual sticks (a real stick on the machine must
// not fly the test) and a calibration file of the test's own (never the
// user's), removed afterwards.
class VirtualJoystickTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SDL_InitSubSystem(SDL_INIT_JOYSTICK), 0) << SDL_GetError();
    dir_ = std::filesystem::temp_directory_path() / ("pheagle_js_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    opt_.calibration_file = dir_ / "joysticks.toml";
    opt_.name_filter = "PhEagle";
  }
  void TearDown() override {
    SDL_QuitSubSystem(SDL_INIT_JOYSTICK);
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
  JoystickSourceOptions opt_;
};

}  // namespace pheagle::testing
