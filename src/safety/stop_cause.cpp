#include "safety/stop_cause.h"

#include <array>

namespace pheagle::safety {

namespace {
constexpr std::array<std::string_view, 10> kNames = {"stop",  "pause",      "reset",   "scenario_change", "crash",
                                                     "non_finite", "overruns", "signal", "exception", "forces_off"};
}

std::string_view to_string(StopCause c) { return first_cause_name(bit(c)); }

std::string_view first_cause_name(std::uint32_t mask) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (mask & (1u << i)) return kNames[i];
  return "";
}

}  // namespace pheagle::safety
