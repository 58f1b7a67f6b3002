#pragma once
// "Any scenario may start from a trim point": the scenario table
//   [trim]
//   vt_fps = 150        # or speed = "90 kt"       (default: the SAD's U1)
//   alt_ft = 1000       # or "300 m"               (default: the SAD's altitude)
//   gamma = "2 deg"     # flight path angle, + up  (default 0)
//   bank = "30 deg"     # or turn_rate = "3 deg/s" (default: straight)
//   # limits of an acceptable trim (fdm/trim.h TrimLimits), all optional:
//   alpha_max = "20 deg", elevator_max = "25 deg", aileron_max = "20 deg",
//   rudder_max = "25 deg", throttle_min = 0, throttle_max = 1
// makes the loader trim the aircraft (fdm/trim.h) in the scenario's own
// atmosphere, start the 6-DOF at the trimmed state, and put each control's
// trim value under its source: a control the scenario drives flies
// trim + its input (the shape's `offset`, a constant's `value`, or an extra
// constant shape in a `sum`); a control it does not drive is held at trim.
// A `csv` replay is flown as recorded (recorded controls are absolute).
// With [trim], [initial] may set only north_ft, east_ft and psi (the trim
// decides the rest); anything else is refused with both places named.
#include <string>

#include "fdm/trim.h"
#include "sim/block_registry.h"
#include "sim/config.h"

namespace pheagle {

// The request of a [trim] table for `model` (defaults above); density from
// `atmosphere` at the trim altitude. Reads every key it accepts.
// air_alt_offset_ft: the atmosphere block's alt_offset_ft (its air is that of alt_ft - offset).
// The altitude defaults to `default_alt_ft` (the 6-DOF's initial altitude:
// [initial] alt_ft, or the SAD's).
TrimRequest read_trim_request(const Config& trim, const SixDofModel& model, double default_alt_ft,
                              const Us76Atmosphere& atmosphere,
                              double air_alt_offset_ft = 0);
TrimOptions read_trim_options(const Config& trim);

// Trims the aircraft of a scenario: builds the 6-DOF and the atmosphere from
// their tables (through the registry, so exactly the scenario's models) and
// solves the request of `trim`. InputError when no trim exists.
TrimResult trim_scenario_aircraft(const Config& trim, const Config& aircraft_params,
                                  const Config& atmosphere_params, const BlockRegistry& registry,
                                  const LoadContext& load);

// Refuses [initial] keys that the trim decides (see above).
void check_initial_with_trim(const Config& initial, const Config& trim);

// Writes the trimmed state into the 6-DOF's parameters (alt_ft, u/v/w_fps,
// phi, theta, p, q, r; keeps north_ft, east_ft, psi).
void apply_trim_state(Config& aircraft_params, const TrimResult& t, const Config& trim);

// The trimmed value of a control ("elevator", "aileron", "rudder", "throttle").
double trim_control_value(const TrimResult& t, const std::string& control);

// A copy of an [inputs] table that flies trim + the input (see above).
Config input_table_with_trim(const Config& input, double trim_value, const std::string& unit);

}  // namespace pheagle
