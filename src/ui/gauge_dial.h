#pragma once
// One steam gauge drawn as a dial (ImGui draw list: a circle, ticks, a
// needle): the needle sweeps 270 degrees, from the lower left at the D/A
// card's lowest volts to the lower right at its highest, so a dial turns as
// the real needle does for the volts the station writes (a reversed gauge,
// min > max, turns backwards in value, as wired).
#include <string_view>

namespace pheagle {

struct DialPoint {
  float x = 0, y = 0;
};

// The needle's angle in screen radians (y down, clockwise from +x) for
// `volts` on [v_min, v_max], clamped: 135 deg at v_min, 405 deg at v_max.
double dial_needle_angle_rad(double volts, double v_min, double v_max);

// Draws the dial at the cursor (an item of 2 radius x 2 radius plus two text
// lines) and returns the needle's tip in screen pixels. Inside an ImGui frame.
DialPoint gauge_dial(std::string_view label, double value, double volts, double v_min, double v_max, float radius);

}  // namespace pheagle
