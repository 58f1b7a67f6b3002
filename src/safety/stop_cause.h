#pragma once
// What ramps the forces to zero (issue 14 item 4). Held causes keep the
// forces at zero until they clear (pause until resume, crash until reset,
// forces off until forces on); momentary causes ramp to zero and then ramp
// back in over ramp_in_s (reset, scenario change, a non-finite value, a
// streak of overruns); final causes end the flight after the ramp (stop,
// a signal, an exception). The watchdog's zero is not a ramp: it is the
// last resort when the stage itself stopped running (safety/force_outputs.h).
#include <cstdint>
#include <string_view>

namespace pheagle::safety {

enum class StopCause : std::uint32_t {
  stop = 1u << 0,             // end of the flight (duration, kStop, window closed)
  pause = 1u << 1,
  reset = 1u << 2,            // reset or restore of a snapshot
  scenario_change = 1u << 3,
  crash = 1u << 4,
  non_finite = 1u << 5,       // a NaN or Inf in the command or the state
  overruns = 1u << 6,         // a streak of late steps
  signal = 1u << 7,           // SIGINT, SIGTERM, SIGHUP, SIGQUIT
  exception = 1u << 8,
  forces_off = 1u << 9,       // the instructor's "forces off"
};

inline constexpr std::uint32_t bit(StopCause c) { return static_cast<std::uint32_t>(c); }
// "pause", "forces_off", ...: the names docs, logs and the panel show.
std::string_view to_string(StopCause c);
// The first cause set in `mask` ("" when none).
std::string_view first_cause_name(std::uint32_t mask);

}  // namespace pheagle::safety
