// The atmosphere fed what a diverging flight produces: NaN, infinities and
// absurd altitudes. Before the fix a NaN altitude reached
// us76_molecular_weight_ratio, whose static_cast<int>(NaN) indexed its table
// out of bounds (issue 12, item 1).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fdm/atmosphere_us76.h"

namespace pheagle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(AtmosphereNonFinite, NaNAltitudeGivesNaNAirSoTheRunCanNameIt) {
  const AtmosphereSample s = Us76Atmosphere().at_geometric_m(kNaN);
  EXPECT_TRUE(std::isnan(s.temperature_K));
  EXPECT_TRUE(std::isnan(s.pressure_Pa));
  EXPECT_TRUE(std::isnan(s.density_kgm3));
  EXPECT_TRUE(std::isnan(s.sound_speed_mps));
  EXPECT_TRUE(std::isnan(us76_molecular_weight_ratio(kNaN)));
}

// Beyond the standard the state is held at its ends: the 1976 table's 86 km
// row (T 186.87 K, p 0.37338 Pa, rho 6.958e-6 kg/m^3) and its -5 km
// geometric row (T 320.676 K, p 1.7776e5 Pa).
TEST(AtmosphereNonFinite, InfiniteAndHugeAltitudesHoldThePublishedEndRows) {
  const Us76Atmosphere atm;
  for (double h : {kInf, 1e300, std::numeric_limits<double>::max()}) {
    const AtmosphereSample s = atm.at_geometric_m(h);
    EXPECT_NEAR(s.temperature_K, 186.87, 0.01) << h;
    EXPECT_NEAR(s.pressure_Pa, 0.37338, 0.0001) << h;
    EXPECT_NEAR(s.density_kgm3, 6.958e-6, 0.001e-6) << h;
  }
  EXPECT_NEAR(us76_molecular_weight_ratio(kInf), 0.999579, 1e-12);
  EXPECT_NEAR(us76_molecular_weight_ratio(1e300), 0.999579, 1e-12);
  for (double h : {-kInf, -1e300}) {
    const AtmosphereSample s = atm.at_geometric_m(h);
    EXPECT_NEAR(s.temperature_K, 320.676, 0.001) << h;
    EXPECT_NEAR(s.pressure_Pa, 1.7776e5, 10) << h;
  }
}

}  // namespace
}  // namespace pheagle
