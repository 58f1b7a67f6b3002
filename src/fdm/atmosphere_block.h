#pragma once
// The atmosphere block: US Standard Atmosphere 1976 (fdm/atmosphere_us76.h)
// in English units, for a geometric altitude.
//
// @system atmosphere
//   Input:   alt_ft            (1, ft, feedthrough)  geometric altitude
//   Outputs: temperature_K     (1, K, direct)
//            pressure_psf      (1, psf, direct)
//            density_slugft3   (1, slug/ft^3, direct)
//            sound_speed_fps   (1, ft/s, direct)
//   States:  none
//   Params:  sea_level_temperature_K (288.15), sea_level_pressure_Pa
//            (101325): a non-standard day is the 1976 temperature profile
//            shifted by T_sl - 288.15 K, pressure hydrostatic from p_sl.
//            Or, instead of sea_level_pressure_Pa, match_density_slugft3 with
//            match_alt_ft (default 0 ft): the sea-level pressure is scaled so
//            the density at match_alt_ft is exactly the given one (the
//            thesis's "trimmed atmosphere": the Navion's SAD density
//            0.00237254 at 2.153 ft), temperatures unchanged.
//            alt_offset_ft (0 ft): the air at alt_ft is the 1976 air at
//            alt_ft - alt_offset_ft (a density-altitude offset: a scenario
//            flies the SAD's air a few thousand feet up; [atmosphere]
//            sad_air_at_ft in a scenario sets it, docs/scenarios.md).
//   Equations: atmosphere_us76.h; valid -5 km to 86 km geometric, clamped
//            outside (above 86 km the 1976 model is a different formulation).
//   Conversions: 1 ft = 0.3048 m, 1 psf = 47.880259 Pa, 1 slug/ft^3 =
//            515.37882 kg/m^3.
#include <memory>
#include <string>

#include "fdm/atmosphere_us76.h"
#include "sim/block.h"
#include "sim/block_registry.h"

namespace pheagle {

class AtmosphereBlock final : public Block {
 public:
  // Requires what Us76Atmosphere requires (the factory checks user input).
  AtmosphereBlock(std::string name, double sea_level_temperature_K, double sea_level_pressure_Pa,
                  double alt_offset_ft = 0);

  const Us76Atmosphere& model() const { return atm_; }
  double alt_offset_ft() const { return alt_offset_ft_; }

  void calc_direct_outputs(const BlockContext& c) const override;

 private:
  // Fixed at load (declared as non-tunable parameters for documentation).
  Us76Atmosphere atm_;
  double alt_offset_ft_;
  InputPort alt_;
  OutputPort t_, p_, rho_, a_;
};

// English-unit sample at a geometric altitude in ft (for trim, tests, tools).
struct AtmosphereSampleEnglish {
  double temperature_K, pressure_psf, density_slugft3, sound_speed_fps;
};
AtmosphereSampleEnglish atmosphere_at_ft(const Us76Atmosphere& atm, double alt_ft);

inline constexpr double kPaPerPsf = 4.4482216152605 / (0.3048 * 0.3048);
inline constexpr double kKgm3PerSlugft3 = 14.593902937206364 / (0.3048 * 0.3048 * 0.3048);

BlockType atmosphere_block_type();

}  // namespace pheagle
