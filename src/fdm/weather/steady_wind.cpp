#include "fdm/weather/steady_wind.h"

#include <algorithm>
#include <cmath>

namespace pheagle::weather {

double shear_roughness_ft(ShearTerrain terrain) {
  return terrain == ShearTerrain::kTerminalPhase ? 0.15 : 2.0;
}

double shear_factor(ShearTerrain terrain, double height_agl_ft) {
  const double z0 = shear_roughness_ft(terrain);
  const double h = std::clamp(height_agl_ft, 3.0, 1000.0);
  return std::log(h / z0) / std::log(20.0 / z0);
}

Eigen::Vector3d steady_wind_ned_fps(const SteadyWind& wind, double height_agl_ft) {
  const double speed =
      wind.speed_fps * (wind.shear ? shear_factor(wind.terrain, height_agl_ft) : 1.0);
  // Blowing toward from + 180 deg.
  return {-speed * std::cos(wind.from_rad), -speed * std::sin(wind.from_rad), 0.0};
}

}  // namespace pheagle::weather
