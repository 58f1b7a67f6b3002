#pragma once
// The state a view draws at its own display time, from the last two states
// received (a view runs at its frame rate, the sim at its step rate).
//   display time between the two      interpolate;
//   up to one step after the newest   extrapolate along the same line;
//   later than that                   hold where the extrapolation stopped
//                                     (a view without data says so; see
//                                     VisualStreamFilter::silent);
//   before the older one              hold the older one.
// Linear in every field; phi and psi along the shorter way round (+-pi);
// the quaternion along the great circle (a constant body rate about a fixed
// axis is reproduced exactly). Pure, allocation-free.
#include "sim/vehicle_snapshot.h"

namespace pheagle::net {

enum class ViewMode { interpolated, extrapolated, held };

struct ViewState {
  VehicleSnapshot state;
  ViewMode mode = ViewMode::held;
};

ViewState state_at_display_time(const VehicleSnapshot& older, const VehicleSnapshot& newer, double display_time_s);

}  // namespace pheagle::net
