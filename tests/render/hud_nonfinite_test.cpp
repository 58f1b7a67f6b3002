// The HUD fed a diverged state (issue 12, item 1): NaN, infinite and 1e300
// values. Before the fix the readouts converted them with int(lround(x))
// (undefined; INT_MIN in practice) and a tape at 1e300 ft looped forever
// because v += 100 no longer moved v.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hud/hud_layout.h"
#include "render/view_presets.h"

namespace pheagle {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

HudFrame layout(const VehicleSnapshot& s) {
  VehicleSnapshot level;  // the camera from a sane pose: only the readouts see the bad values
  const PinholeCamera cam(camera_pose(level, view_preset("front")), Viewport{0, 0, 1024, 768});
  HudFrame f;
  compute_hud(HudLayoutKind::kFull, s, cam, &f);
  return f;
}

TEST(HudNonFinite, UndisplayableValuesReadAsDashes) {
  for (double bad : {kNaN, kInf, -kInf, 1e300, -1e300}) {
    VehicleSnapshot s;
    s.vt_fps = bad;
    s.alt_ft = bad;
    s.psi_rad = bad;
    s.vdown_fps = bad;
    const HudFrame f = layout(s);
    EXPECT_EQ(f.readouts.airspeed_kt, kNoReadout) << bad;
    EXPECT_EQ(f.readouts.altitude_ft, kNoReadout) << bad;
    EXPECT_EQ(f.readouts.heading_deg, kNoReadout) << bad;
    EXPECT_EQ(f.readouts.vertical_speed_fpm, kNoReadout) << bad;
  }
}

TEST(HudNonFinite, LargeButFiniteValuesStillRead) {
  VehicleSnapshot s;
  s.alt_ft = 3.0e9;  // beyond int, inside 2^53: digits, not dashes or INT_MIN
  s.vt_fps = 1.687809857 * 1.0e6;
  const HudFrame f = layout(s);
  EXPECT_EQ(f.readouts.altitude_ft, "3000000000");
  EXPECT_EQ(f.readouts.airspeed_kt, "1000000");
}

}  // namespace
}  // namespace pheagle
