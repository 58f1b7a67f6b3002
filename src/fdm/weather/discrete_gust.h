#pragma once
// The discrete gust of MIL-F-8785C 3.7.4 (also MIL-HDBK-1797 4.9.2):
// "1 - cosine" in the distance x flown through the air since the gust began,
//   v(x) = 0                              x < 0
//   v(x) = (v_m / 2) (1 - cos(pi x / d_m)) 0 <= x <= d_m
//   v(x) = v_m                            x > d_m
// per axis (u, v, w body components, each with its own amplitude v_m and
// length d_m): it ramps smoothly from calm to v_m over d_m and holds. The
// standard tunes d_m to the airplane's modes (d_m = the distance flown in
// half a period excites a mode most). A gust that ends is two of these,
// the second with amplitude -v_m, started where the hold should end.
#include <Eigen/Core>

namespace pheagle::weather {

struct DiscreteGustAxis {
  double amplitude_fps = 0;  // v_m
  double length_ft = 1;      // d_m, > 0
};

struct DiscreteGust {
  DiscreteGustAxis u, v, w;
  double start_ft = 0;  // distance flown through the air at which the gust begins
};

// One axis's velocity at distance x_ft (through the air, since the reference).
double one_minus_cosine_fps(const DiscreteGustAxis& axis, double x_ft);

// The body-axis gust velocity (u_g, v_g, w_g) at distance_ft flown.
Eigen::Vector3d discrete_gust_body_fps(const DiscreteGust& gust, double distance_ft);

}  // namespace pheagle::weather
