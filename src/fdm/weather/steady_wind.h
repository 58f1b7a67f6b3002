#pragma once
// A steady wind by speed and direction, with the wind shear near the
// ground of MIL-F-8785C 3.7.3.3 ("wind speeds for low altitude"): the mean
// wind follows the logarithmic profile from its value at 20 ft,
//   W(h) = W20 ln(h / z0) / ln(20 / z0),   3 ft <= h <= 1000 ft,
// z0 = 0.15 ft for the terminal flight phases (Category C: take-off,
// approach, landing) and 2.0 ft for the others. Outside the standard's
// range h is clamped to it (the 3-ft and 1000-ft speeds hold).
//
// Direction is the meteorological one: where the wind blows FROM, clockwise
// from north, so a wind from 270 deg (west) moves the air east, +E in NED.
#include <Eigen/Core>

namespace pheagle::weather {

enum class ShearTerrain { kTerminalPhase, kOtherPhases };  // z0 = 0.15 ft, 2.0 ft

struct SteadyWind {
  double speed_fps = 0;        // at 20 ft above ground when shear is on; everywhere when off
  double from_rad = 0;         // direction the wind blows from, from north, clockwise
  bool shear = true;
  ShearTerrain terrain = ShearTerrain::kTerminalPhase;
};

double shear_roughness_ft(ShearTerrain terrain);

// W(h) / W20 (1 at 20 ft).
double shear_factor(ShearTerrain terrain, double height_agl_ft);

// The air's velocity in NED (vertical component 0).
Eigen::Vector3d steady_wind_ned_fps(const SteadyWind& wind, double height_agl_ft);

}  // namespace pheagle::weather
