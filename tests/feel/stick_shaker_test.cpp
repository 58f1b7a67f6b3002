// stick_shaker: onset at the angle-of-attack margin, the frequency and the
// amplitude of the recorded force (its Fourier coefficient at 5 Hz and its
// zero crossings), the pusher, and the stall angle from an input.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/control_test_util.h"
#include "sim/units.h"

namespace pheagle::test {
namespace {

// alpha rises at 1 deg/s from 0; stall 15 deg, onset margin 3 deg: the
// shaker starts at alpha = 12 deg, t = 12 s.
struct ShakerRun {
  explicit ShakerRun(const std::string& toml) {
    rig.source("alpha", [](double time_s) { return time_s * kRadPerDeg; });
    rig.add("stick_shaker", "shaker", toml);
    rig.connect("shaker", "alpha_rad", "alpha.y");
    rig.build();
    for (int k = 0; k <= 2000; ++k) {
      t.push_back(rig.sim->time_s());
      cue.push_back(rig.y("shaker.cue_lbf"));
      on.push_back(rig.y("shaker.shaker_on"));
      push.push_back(rig.y("shaker.pusher_on"));
      rig.sim->step();
    }
  }
  double first_time(const std::vector<double>& flag) const {
    for (std::size_t i = 0; i < flag.size(); ++i)
      if (flag[i] > 0.5) return t[i];
    return -1;
  }
  Rig rig;
  std::vector<double> t, cue, on, push;
};

TEST(StickShaker, StartsAtTheMarginBeforeStallAtFiveHertz) {
  ShakerRun r("alpha_stall_rad = \"15 deg\"\nonset_margin_rad = \"3 deg\"\namplitude_lbf = 4.0\n");
  const double onset = r.first_time(r.on);
  EXPECT_NEAR(onset, 12.0, 0.011);
  for (std::size_t i = 0; i < r.t.size() && r.t[i] < onset; ++i) ASSERT_EQ(r.cue[i], 0.0) << r.t[i];

  // 4 s of shaking (20 periods at 5 Hz, 400 samples): the Fourier
  // coefficients over whole periods give the amplitude at 5 Hz and nothing
  // at 4 or 6 Hz.
  const std::size_t start = static_cast<std::size_t>(std::lround(onset * 100.0)) + 1;
  const int n = 400;
  auto amplitude_at = [&](double f_hz) {
    double a = 0, b = 0;
    for (int k = 0; k < n; ++k) {
      const double t = 0.01 * k;
      a += r.cue[start + k] * std::sin(2 * M_PI * f_hz * t);
      b += r.cue[start + k] * std::cos(2 * M_PI * f_hz * t);
    }
    return 2.0 / n * std::hypot(a, b);
  };
  EXPECT_NEAR(amplitude_at(5.0), 4.0, 1e-9);
  EXPECT_LT(amplitude_at(4.0), 1e-9);
  EXPECT_LT(amplitude_at(6.0), 1e-9);

  // Upward zero crossings: one per period, 0.2 s apart.
  std::vector<double> ups;
  for (int k = 1; k < n; ++k)
    if (r.cue[start + k - 1] < 0 && r.cue[start + k] >= 0) ups.push_back(r.t[start + k]);
  ASSERT_GE(ups.size(), 18u);
  EXPECT_NEAR((ups.back() - ups.front()) / static_cast<double>(ups.size() - 1), 0.2, 1e-9);
}

TEST(StickShaker, PusherPushesNoseDownCloserToTheStall) {
  ShakerRun r("alpha_stall_rad = \"15 deg\"\nonset_margin_rad = \"3 deg\"\namplitude_lbf = 0.0\n"
              "pusher_lbf = 20.0\npusher_margin_rad = \"1 deg\"\n");
  EXPECT_NEAR(r.first_time(r.push), 14.0, 0.011);
  for (std::size_t i = 0; i < r.t.size(); ++i)
    ASSERT_EQ(r.cue[i], r.push[i] > 0.5 ? -20.0 : 0.0) << r.t[i];
}

TEST(StickShaker, StallAngleFromTheModel) {
  Rig rig;
  rig.source("alpha", [](double) { return 10.0 * kRadPerDeg; });
  rig.source("stall", [](double t) { return (t < 1.0 ? 20.0 : 12.0) * kRadPerDeg; });
  rig.add("stick_shaker", "shaker", "stall_from_input = true\nonset_margin_rad = \"3 deg\"\n");
  rig.connect("shaker", "alpha_rad", "alpha.y");
  rig.connect("shaker", "alpha_stall_rad", "stall.y");
  Simulation& sim = rig.build();
  EXPECT_EQ(rig.y("shaker.shaker_on"), 0.0);
  EXPECT_NEAR(rig.y("shaker.alpha_margin_rad"), 10.0 * kRadPerDeg, 1e-12);
  sim.run_until(1.5);
  EXPECT_EQ(rig.y("shaker.shaker_on"), 1.0);  // a 12 deg stall: 2 deg of margin, inside 3
}

TEST(StickShaker, BadInput) {
  EXPECT_LOAD_ERROR("stick_shaker", "frequency_hz = 0.0\n", 1, "frequency_hz", "a positive frequency", "0");
  EXPECT_LOAD_ERROR("stick_shaker", "stall_from_input = true\nalpha_stall_rad = 0.25\n", 2,
                    "alpha_stall_rad", "no stall angle", "0.25");
}

}  // namespace
}  // namespace pheagle::test
