#include "fdm/weather/discrete_gust.h"

#include <cmath>
#include <numbers>

namespace pheagle::weather {

double one_minus_cosine_fps(const DiscreteGustAxis& a, double x_ft) {
  if (x_ft <= 0) return 0;
  if (x_ft >= a.length_ft) return a.amplitude_fps;
  return 0.5 * a.amplitude_fps * (1 - std::cos(std::numbers::pi * x_ft / a.length_ft));
}

Eigen::Vector3d discrete_gust_body_fps(const DiscreteGust& g, double distance_ft) {
  const double x = distance_ft - g.start_ft;
  return {one_minus_cosine_fps(g.u, x), one_minus_cosine_fps(g.v, x), one_minus_cosine_fps(g.w, x)};
}

}  // namespace pheagle::weather
