#pragma once
// A key press or release as the window's event loop would receive it,
// pushed onto SDL's queue (the events subsystem must be up). Returns false
// when SDL refused it (the tests assert on that).
#include <SDL.h>

namespace pheagle::testing {

inline bool push_key(SDL_Keycode k, bool down) {
  SDL_Event e{};
  e.type = down ? SDL_KEYDOWN : SDL_KEYUP;
  e.key.state = down ? SDL_PRESSED : SDL_RELEASED;
  e.key.keysym.sym = k;
  return SDL_PushEvent(&e) == 1;
}

}  // namespace pheagle::testing
