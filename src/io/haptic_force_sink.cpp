#include "io/haptic_force_sink.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace pheagle {

namespace {

constexpr const char* kWithout = "flying without stick forces";

bool haptic_subsystem(std::string* why) {
  if (SDL_WasInit(SDL_INIT_HAPTIC) != 0 || SDL_InitSubSystem(SDL_INIT_HAPTIC) == 0) return true;
  *why = fmt::format("SDL's haptic subsystem did not start ({}): {}", SDL_GetError(), kWithout);
  return false;
}

HapticOpenResult from_device(SDL_Haptic* h, const std::string& name) {
  if (h == nullptr) return {nullptr, fmt::format("force feedback of '{}' could not be opened ({}): {}", name, SDL_GetError(), kWithout)};
  if ((SDL_HapticQuery(h) & SDL_HAPTIC_CONSTANT) == 0) {
    SDL_HapticClose(h);
    return {nullptr, fmt::format("force-feedback device '{}' has no constant-force effect (the only one the safety "
                                 "stage drives): {}", name, kWithout)};
  }
  auto sink = std::make_unique<HapticForceSink>(h, name);
  return {std::move(sink), fmt::format("stick forces on '{}' (SDL constant effect, through the safety stage)", name)};
}

}  // namespace

HapticOpenResult open_haptic_for_joystick(SDL_Joystick* js) {
  std::string why;
  if (!haptic_subsystem(&why)) return {nullptr, why};
  const std::string name = js && SDL_JoystickName(js) ? SDL_JoystickName(js) : "(no joystick)";
  if (js == nullptr || SDL_JoystickIsHaptic(js) != 1)
    return {nullptr, fmt::format("joystick '{}' has no force feedback (SDL_JoystickIsHaptic): {}", name, kWithout)};
  return from_device(SDL_HapticOpenFromJoystick(js), name);
}

HapticOpenResult open_first_haptic() {
  std::string why;
  if (!haptic_subsystem(&why)) return {nullptr, why};
  if (SDL_NumHaptics() < 1) return {nullptr, fmt::format("no force-feedback device (SDL_NumHaptics = 0): {}", kWithout)};
  const char* n = SDL_HapticName(0);
  return from_device(SDL_HapticOpen(0), n ? n : "haptic device 0");
}

HapticForceSink::HapticForceSink(SDL_Haptic* haptic, std::string name) : haptic_(haptic), name_(std::move(name)) {
  effect_.type = SDL_HAPTIC_CONSTANT;
  effect_.constant.direction.type = SDL_HAPTIC_CARTESIAN;
  effect_.constant.length = SDL_HAPTIC_INFINITY;
  effect_.constant.level = 0;
  effect_id_ = SDL_HapticNewEffect(haptic_, &effect_);
}

HapticForceSink::~HapticForceSink() {
  SDL_HapticStopAll(haptic_);
  if (effect_id_ >= 0) SDL_HapticDestroyEffect(haptic_, effect_id_);
  SDL_HapticClose(haptic_);
}

void HapticForceSink::stop() {
  if (playing_ && effect_id_ >= 0) SDL_HapticStopEffect(haptic_, effect_id_);
  playing_ = false;
  level_ = 0;
}

void HapticForceSink::write_forces(const safety::SafeForces& f) {
  if (effect_id_ < 0) return;
  const double roll = f.command_norm(safety::ForceAxis::roll), pitch = f.command_norm(safety::ForceAxis::pitch);
  const double mag = std::min(1.0, std::hypot(roll, pitch));
  const auto level = static_cast<Sint16>(std::lround(mag * 32767));
  if (level == 0) {
    stop();
    return;
  }
  // Direction in 1/10000ths (SDL's cartesian), where the force pushes.
  const auto dx = static_cast<Sint32>(std::lround(roll / mag * 10000)), dy = static_cast<Sint32>(std::lround(pitch / mag * 10000));
  if (level == level_ && dx == dir_x_ && dy == dir_y_ && playing_) return;  // the device has it already
  effect_.constant.level = level;
  effect_.constant.direction.dir[0] = dx;
  effect_.constant.direction.dir[1] = dy;
  SDL_HapticUpdateEffect(haptic_, effect_id_, &effect_);
  if (!playing_) SDL_HapticRunEffect(haptic_, effect_id_, 1);
  playing_ = true;
  level_ = level;
  dir_x_ = dx;
  dir_y_ = dy;
}

}  // namespace pheagle
