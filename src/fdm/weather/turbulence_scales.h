#pragma once
// Scale lengths and intensities of continuous turbulence against altitude,
// MIL-F-8785C section 3.7.2 (the same numbers as MIL-HDBK-1797 section
// 4.9.2; 1797 writes the lateral and vertical scales as half of 8785C's, its
// spectra carry the factor 2 back, so the turbulence is the same).
//
// All lengths in the MIL-F-8785C convention (L_u = L_v = L_w at altitude).
//   Low altitude, h < 1000 ft (h clamped to >= 10 ft, as the standard's
//   curves start there), from the wind speed at 20 ft W20:
//     L_w = h,  L_u = L_v = h / (0.177 + 0.000823 h)^1.2
//     sigma_w = 0.1 W20,  sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4
//     W20 by severity: light 15 kt, moderate 30 kt, severe 45 kt.
//   Medium/high altitude, h > 2000 ft:
//     L_u = L_v = L_w = 1750 ft (Dryden) or 2500 ft (von Karman)
//     sigma_u = sigma_v = sigma_w from the probability-of-exceedance curves:
//     light 1e-2, moderate 1e-3, severe 1e-5, linear in altitude between
//     the tabulated points, the last point held above 80 000 ft.
//   1000 ft .. 2000 ft: each sigma and L linear in h between its low-altitude
//   value at 1000 ft and its medium-altitude value at 2000 ft.

namespace pheagle::weather {

enum class TurbulenceForm { kDryden, kVonKarman };
enum class TurbulenceSeverity { kLight, kModerate, kSevere };

struct TurbulenceScales {
  double sigma_u_fps = 0, sigma_v_fps = 0, sigma_w_fps = 0;
  double lu_ft = 0, lv_ft = 0, lw_ft = 0;
};

// W20 of a severity (MIL-F-8785C 3.7.2.3), ft/s.
double wind_at_20ft_fps(TurbulenceSeverity severity);

// The scales for any altitude (the blending above).
TurbulenceScales turbulence_scales(TurbulenceForm form, TurbulenceSeverity severity, double alt_ft);

// The low-altitude model alone for a given W20 (any altitude; h clamped to 10 .. 1000 ft).
TurbulenceScales low_altitude_scales(double alt_ft, double w20_fps);

// The medium/high-altitude model alone (h clamped to the table, 500 .. 80 000 ft).
TurbulenceScales high_altitude_scales(TurbulenceForm form, TurbulenceSeverity severity,
                                      double alt_ft);

}  // namespace pheagle::weather
