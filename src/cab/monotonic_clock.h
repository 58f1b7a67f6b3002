#pragma once
// Seconds on the steady clock: the time base of the link's timeouts.
#include <chrono>

namespace pheagle::cab {

inline double monotonic_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace pheagle::cab
